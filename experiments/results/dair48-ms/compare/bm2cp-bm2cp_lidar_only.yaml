a: experiments/results/dair48-ms/predictions/bm2cp.npz
b: experiments/results/dair48-ms/predictions/bm2cp_lidar_only.npz
metadata_a: {checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
metadata_b: {checkpoint: /work/runs/dair48v2/bm2cp_lidar_only-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp_lidar_only, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false,
  sensors: 'ego=both,nearby=both', split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9256876579139501, '0.5': 0.9013125582269274, '0.7': 0.572019095995311}
ap_b: {'0.3': 0.9217064042766618, '0.5': 0.8843775000437607, '0.7': 0.502787788945655}
difference: {'0.3': 0.003981253637288296, '0.5': 0.01693505818316665, '0.7': 0.06923130704965597}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': -0.005942226845121472, '0.5': 0.002599225858611283, '0.7': 0.02473758065899923}
  upper: {'0.3': 0.013300988471293634, '0.5': 0.0303331505079175, '0.7': 0.11533321964871998}
  share_positive: {'0.3': 0.785, '0.5': 0.992, '0.7': 0.999}
