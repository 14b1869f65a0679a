checkpoint: /work/runs/dair48/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9181247762238707, '0.5': 0.8864186624182302, '0.7': 0.5227718375306654}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.901306097400853, '0.5': 0.8653058638595458, '0.7': 0.47832015189734756}
  upper: {'0.3': 0.9354807261375835, '0.5': 0.909016270517517, '0.7': 0.5729215485829349}
recall: {'0.3': 0.9286221590909091, '0.5': 0.9002130681818182, '0.7': 0.6491477272727273}
true_positives: {'0.3': 2615, '0.5': 2535, '0.7': 1828}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3102
communication: {frames: 160, mean_elements: 19141.025, mean_bytes: 79264.925, log2_volume: 14.224380467619072, mean_nonzero: 10165.625,
  log2_l0: 13.311411296815857, mean_value_elements: 17586.4, log2_value_elements: 14.102172567663713}
