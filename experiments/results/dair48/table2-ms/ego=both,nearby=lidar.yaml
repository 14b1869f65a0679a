checkpoint: /work/runs/dair48/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=lidar
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9165630279264089, '0.5': 0.8826194033577066, '0.7': 0.5265626001141037}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.899649000115624, '0.5': 0.8618592040424822, '0.7': 0.48198115251355467}
  upper: {'0.3': 0.9336314035062514, '0.5': 0.9051263197414167, '0.7': 0.5812210425062572}
recall: {'0.3': 0.9268465909090909, '0.5': 0.8970170454545454, '0.7': 0.6484375}
true_positives: {'0.3': 2610, '0.5': 2526, '0.7': 1826}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3109
communication: {frames: 160, mean_elements: 3569.26875, mean_bytes: 14866.00625, log2_volume: 11.801412818633757, mean_nonzero: 1462.63125,
  log2_l0: 10.514350376180682, mean_value_elements: 3061.0, log2_value_elements: 11.579787329526992}
