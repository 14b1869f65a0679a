checkpoint: /work/runs/dair48/bm2cp-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: validate
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9092040436651306, '0.5': 0.8538808751208276, '0.7': 0.49077945906843756}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8842971345218081, '0.5': 0.8214481801983827, '0.7': 0.4451510052234508}
  upper: {'0.3': 0.9380282891573435, '0.5': 0.8917514102723343, '0.7': 0.5458105784351459}
recall: {'0.3': 0.923951670220327, '0.5': 0.8706467661691543, '0.7': 0.6076759061833689}
true_positives: {'0.3': 1300, '0.5': 1225, '0.7': 855}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1585
communication: {frames: 80, mean_elements: 12587.175, mean_bytes: 51274.475, log2_volume: 13.619666907974842, mean_nonzero: 4637.0,
  log2_l0: 12.178976011374525, mean_value_elements: 11580.0, log2_value_elements: 13.4993476328766}
