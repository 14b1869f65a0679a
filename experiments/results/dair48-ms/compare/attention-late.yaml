a: experiments/results/dair48-ms/predictions/attention.npz
b: experiments/results/dair48-ms/predictions/late.npz
metadata_a: {checkpoint: /work/runs/dair48/attention-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: attention, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
metadata_b: {checkpoint: /work/runs/dair48/no_fusion-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: no_fusion -> late, comm_range: 100.0, dataset: /work/data/dair-lite-48, max_agents: 2,
  max_cameras: null, model: no_fusion, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9398813494588827, '0.5': 0.9113120555859068, '0.7': 0.5458580448426468}
ap_b: {'0.3': 0.9221658624979773, '0.5': 0.8735554683267782, '0.7': 0.46763091423761827}
difference: {'0.3': 0.017715486960905413, '0.5': 0.03775658725912856, '0.7': 0.0782271306050285}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.005736007948932235, '0.5': 0.020054707829845867, '0.7': 0.04171616624157927}
  upper: {'0.3': 0.031627385634026325, '0.5': 0.05724028747292434, '0.7': 0.11505866658483165}
  share_positive: {'0.3': 0.998, '0.5': 1.0, '0.7': 1.0}
