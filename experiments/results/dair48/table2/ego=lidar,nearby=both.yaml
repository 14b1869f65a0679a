checkpoint: /work/runs/dair48/bm2cp-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=lidar,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9254264020917687, '0.5': 0.8832296267487653, '0.7': 0.4995687298952528}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.907711026229074, '0.5': 0.8613125552705186, '0.7': 0.4521018898614651}
  upper: {'0.3': 0.9440665332919497, '0.5': 0.9066044868501373, '0.7': 0.5504433264266463}
recall: {'0.3': 0.9371448863636364, '0.5': 0.9002130681818182, '0.7': 0.6225142045454546}
true_positives: {'0.3': 2639, '0.5': 2535, '0.7': 1753}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3249
communication: {frames: 160, mean_elements: 54248.59375, mean_bytes: 219503.21875, log2_volume: 15.72729811957299, mean_nonzero: 19500.2,
  log2_l0: 14.25120130032067, mean_value_elements: 53103.0, log2_value_elements: 15.696505746470875}
