a: experiments/results/dair48-ms/predictions/bm2cp.npz
b: /work/main/experiments/results/dair48/predictions/bm2cp-ms.npz
metadata_a: {checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
metadata_b: {checkpoint: /work/runs/dair48/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9256876579139501, '0.5': 0.9013125582269274, '0.7': 0.572019095995311}
ap_b: {'0.3': 0.9181247762238707, '0.5': 0.8864186624182302, '0.7': 0.5227718375306654}
difference: {'0.3': 0.007562881690079459, '0.5': 0.014893895808697155, '0.7': 0.049247258464645616}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.0026922594964566456, '0.5': 0.006553471121567144, '0.7': 0.017755629199729717}
  upper: {'0.3': 0.012070359607397545, '0.5': 0.0236455461301713, '0.7': 0.07787009265808872}
  share_positive: {'0.3': 0.998, '0.5': 1.0, '0.7': 0.999}
