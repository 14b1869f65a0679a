checkpoint: /work/runs/dair48/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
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
ap: {'0.3': 0.9154185196934395, '0.5': 0.8882450845847487, '0.7': 0.5850888438243881}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8882767098158514, '0.5': 0.8601747340923259, '0.7': 0.5224057538906915}
  upper: {'0.3': 0.9454867214515504, '0.5': 0.9180870384852005, '0.7': 0.6482663949059794}
recall: {'0.3': 0.9289267945984364, '0.5': 0.9040511727078892, '0.7': 0.681592039800995}
true_positives: {'0.3': 1307, '0.5': 1272, '0.7': 959}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1545
communication: {frames: 80, mean_elements: 141903.3, mean_bytes: 584813.6, log2_volume: 17.114548614492616, mean_nonzero: 71461.6,
  log2_l0: 16.12488059526698, mean_value_elements: 137603.2, log2_value_elements: 17.07015449513416}
