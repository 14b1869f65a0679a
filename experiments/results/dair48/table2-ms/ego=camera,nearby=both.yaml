checkpoint: /work/runs/dair48/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=camera,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.3794005978510467, '0.5': 0.3490455399269321, '0.7': 0.13218835299943144}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.29957983663937615, '0.5': 0.27483780063316343, '0.7': 0.09828947464937335}
  upper: {'0.3': 0.44771699043138513, '0.5': 0.415614126785185, '0.7': 0.16347249440275044}
recall: {'0.3': 0.38636363636363635, '0.5': 0.3639914772727273, '0.7': 0.19886363636363635}
true_positives: {'0.3': 1088, '0.5': 1025, '0.7': 560}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 1219
communication: {frames: 160, mean_elements: 18526.725, mean_bytes: 76508.85625, log2_volume: 14.177320255850299, mean_nonzero: 10153.03125,
  log2_l0: 13.309622896758857, mean_value_elements: 17565.2, log2_value_elements: 14.10043238294523}
