checkpoint: /work/runs/dair48v2/bm2cp_dropout-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9212075364623551, '0.5': 0.8753101075895653, '0.7': 0.5304484043756772}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9009058511451089, '0.5': 0.8502263094100821, '0.7': 0.47457395561608257}
  upper: {'0.3': 0.9409148714990334, '0.5': 0.8998692877031762, '0.7': 0.5892674496565578}
recall: {'0.3': 0.9360795454545454, '0.5': 0.8934659090909091, '0.7': 0.6395596590909091}
true_positives: {'0.3': 2636, '0.5': 2516, '0.7': 1801}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3236
communication: {frames: 160, mean_elements: 4195.65, mean_bytes: 17447.45625, log2_volume: 12.034678618362577, mean_nonzero: 2037.9625,
  log2_l0: 10.992911789766511, mean_value_elements: 3668.4, log2_value_elements: 11.840935242720764}
