checkpoint: /work/runs/dair48v3/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9211543543822731, '0.5': 0.8840316215836623, '0.7': 0.5433684232209779}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9042130967769879, '0.5': 0.867081045336868, '0.7': 0.49996109703407426}
  upper: {'0.3': 0.9399961591070007, '0.5': 0.903947552171561, '0.7': 0.5846713215841853}
recall: {'0.3': 0.9332386363636364, '0.5': 0.9009232954545454, '0.7': 0.6665482954545454}
true_positives: {'0.3': 2628, '0.5': 2537, '0.7': 1877}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3108
communication: {frames: 160, mean_elements: 5148.40625, mean_bytes: 21598.375, log2_volume: 12.329910182769263, mean_nonzero: 2027.78125,
  log2_l0: 10.985686312465898, mean_value_elements: 4017.8, log2_value_elements: 11.97219003534614}
