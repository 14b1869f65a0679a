a: /work/runs/dair48v3/results/bm2cp_lidar_only-ms-topk-dair.npz
b: experiments/results/dair48-ms/predictions/bm2cp_lidar_only.npz
metadata_a: {checkpoint: /work/runs/dair48v3/bm2cp_lidar_only-ms-topk-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp_lidar_only, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false,
  sensors: 'ego=both,nearby=both', split: test}
metadata_b: {checkpoint: /work/runs/dair48v2/bm2cp_lidar_only-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp_lidar_only, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false,
  sensors: 'ego=both,nearby=both', split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9159374651112464, '0.5': 0.8818357120345257, '0.7': 0.5668475664767199}
ap_b: {'0.3': 0.9217064042766618, '0.5': 0.8843775000437607, '0.7': 0.502787788945655}
difference: {'0.3': -0.005768939165415432, '0.5': -0.002541788009234991, '0.7': 0.06405977753106484}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': -0.013424855378413003, '0.5': -0.015971974721877925, '0.7': 0.023378390000352942}
  upper: {'0.3': 0.0021555963108760455, '0.5': 0.011988410638913954, '0.7': 0.10894407693021693}
  share_positive: {'0.3': 0.093, '0.5': 0.355, '0.7': 1.0}
