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
ap: {'0.3': 0.9087978182941986, '0.5': 0.8552542851349791, '0.7': 0.4914696403983945}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8837516635024205, '0.5': 0.8228195733030605, '0.7': 0.4459966518731495}
  upper: {'0.3': 0.9370690970101102, '0.5': 0.893704311493889, '0.7': 0.5456157857127634}
recall: {'0.3': 0.9232409381663113, '0.5': 0.8720682302771855, '0.7': 0.6076759061833689}
true_positives: {'0.3': 1299, '0.5': 1227, '0.7': 855}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1580
communication: {frames: 80, mean_elements: 10870.275, mean_bytes: 44336.075, log2_volume: 13.408100818177575, mean_nonzero: 3991.0375,
  log2_l0: 11.96254811921407, mean_value_elements: 9880.8, log2_value_elements: 13.270412139155063}
