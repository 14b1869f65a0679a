a: /work/runs/dair48v3/results/bm2cp_lidar_only-ms-topk-dair.npz
b: /work/runs/dair48v3/results/where2comm-ms-dair.npz
metadata_a: {checkpoint: /work/runs/dair48v3/bm2cp_lidar_only-ms-topk-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp_lidar_only, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false,
  sensors: 'ego=both,nearby=both', split: test}
metadata_b: {checkpoint: /work/runs/dair48v3/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: where2comm, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false,
  sensors: 'ego=both,nearby=both', split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9159374651112464, '0.5': 0.8818357120345257, '0.7': 0.5668475664767199}
ap_b: {'0.3': 0.9319600607231648, '0.5': 0.9088371033335547, '0.7': 0.5977236505412755}
difference: {'0.3': -0.016022595611918433, '0.5': -0.02700139129902901, '0.7': -0.030876084064555664}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': -0.025406466189995036, '0.5': -0.040349897261607474, '0.7': -0.06355110006740976}
  upper: {'0.3': -0.006027998474488898, '0.5': -0.01407219625028533, '0.7': 0.00032949858313782607}
  share_positive: {'0.3': 0.0, '0.5': 0.0, '0.7': 0.027}
