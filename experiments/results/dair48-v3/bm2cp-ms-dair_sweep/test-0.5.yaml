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
ap: {'0.3': 0.9201782616395087, '0.5': 0.8820371233502414, '0.7': 0.5395629018797892}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9025592321457735, '0.5': 0.8640559691271152, '0.7': 0.4972015433722664}
  upper: {'0.3': 0.939213817255767, '0.5': 0.902078667787638, '0.7': 0.5806283103237148}
recall: {'0.3': 0.9321732954545454, '0.5': 0.8987926136363636, '0.7': 0.6619318181818182}
true_positives: {'0.3': 2625, '0.5': 2531, '0.7': 1864}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3104
communication: {frames: 160, mean_elements: 4352.9, mean_bytes: 18319.925, log2_volume: 12.087761161860898, mean_nonzero: 1600.025,
  log2_l0: 10.64387873170863, mean_value_elements: 3246.4, log2_value_elements: 11.664625054869296}
