checkpoint: /work/runs/dair48/bm2cp-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9258985915812675, '0.5': 0.8827099845439356, '0.7': 0.5040448310818593}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.909867022960812, '0.5': 0.8618457044425478, '0.7': 0.4589664997600736}
  upper: {'0.3': 0.9430353080294868, '0.5': 0.9049230967816347, '0.7': 0.5531800741343319}
recall: {'0.3': 0.9371448863636364, '0.5': 0.8991477272727273, '0.7': 0.62890625}
true_positives: {'0.3': 2639, '0.5': 2532, '0.7': 1771}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3227
communication: {frames: 160, mean_elements: 54661.20625, mean_bytes: 221359.975, log2_volume: 15.738229676799724, mean_nonzero: 19500.2,
  log2_l0: 14.25120130032067, mean_value_elements: 53103.0, log2_value_elements: 15.696505746470875}
