a: /work/runs/dair48v3/results/bm2cp-ms-headimp-dair.npz
b: /work/runs/dair48v3/results/bm2cp-ms-dair.npz
metadata_a: {checkpoint: /work/runs/dair48v3/bm2cp-ms-headimp-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
metadata_b: {checkpoint: /work/runs/dair48v3/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9024719231106013, '0.5': 0.8657433070024825, '0.7': 0.5343034020728137}
ap_b: {'0.3': 0.9221192913983673, '0.5': 0.8856389956847883, '0.7': 0.5444721109222297}
difference: {'0.3': -0.01964736828776603, '0.5': -0.019895688682305845, '0.7': -0.010168708849416008}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': -0.033022461576795184, '0.5': -0.03660704958980591, '0.7': -0.04849388665910156}
  upper: {'0.3': -0.007936272446939702, '0.5': -0.004695234360278061, '0.7': 0.03045272953221962}
  share_positive: {'0.3': 0.001, '0.5': 0.006, '0.7': 0.304}
