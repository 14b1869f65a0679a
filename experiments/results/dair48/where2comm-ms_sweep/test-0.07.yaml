checkpoint: /work/runs/dair48/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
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
ap: {'0.3': 0.9270664559576283, '0.5': 0.8975591318372932, '0.7': 0.6078634355604775}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9087216679560352, '0.5': 0.8759873645773367, '0.7': 0.5632755048562708}
  upper: {'0.3': 0.9460220871827785, '0.5': 0.9201068756240447, '0.7': 0.662274878186558}
recall: {'0.3': 0.9382102272727273, '0.5': 0.9112215909090909, '0.7': 0.7059659090909091}
true_positives: {'0.3': 2642, '0.5': 2566, '0.7': 1988}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3150
communication: {frames: 160, mean_elements: 14586.20625, mean_bytes: 60112.85, log2_volume: 13.832317078705215, mean_nonzero: 6475.6625,
  log2_l0: 12.660812081564995, mean_value_elements: 14144.2, log2_value_elements: 13.787922959346762}
