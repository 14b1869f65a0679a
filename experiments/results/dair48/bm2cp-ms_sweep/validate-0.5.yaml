checkpoint: /work/runs/dair48/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: validate
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8956059048033923, '0.5': 0.8640033256721723, '0.7': 0.5144577072569678}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8680741977430002, '0.5': 0.8400219401470611, '0.7': 0.43586586173625236}
  upper: {'0.3': 0.9276988023162299, '0.5': 0.892093106458522, '0.7': 0.5934103315443823}
recall: {'0.3': 0.9097370291400142, '0.5': 0.8820184790334044, '0.7': 0.6311300639658849}
true_positives: {'0.3': 1280, '0.5': 1241, '0.7': 888}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1551
communication: {frames: 80, mean_elements: 4042.5875, mean_bytes: 16996.175, log2_volume: 11.98106328518846, mean_nonzero: 1452.75,
  log2_l0: 10.50457073932441, mean_value_elements: 3060.4, log2_value_elements: 11.579504512842146}
