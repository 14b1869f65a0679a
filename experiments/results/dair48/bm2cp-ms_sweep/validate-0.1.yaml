checkpoint: /work/runs/dair48/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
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
ap: {'0.3': 0.8954300219572341, '0.5': 0.8650107000243534, '0.7': 0.5219196779570334}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.869040253117779, '0.5': 0.8400010294054034, '0.7': 0.4468557276821658}
  upper: {'0.3': 0.926505311695291, '0.5': 0.8942209391951638, '0.7': 0.6001269380497233}
recall: {'0.3': 0.9097370291400142, '0.5': 0.8834399431414357, '0.7': 0.6375266524520256}
true_positives: {'0.3': 1280, '0.5': 1243, '0.7': 897}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1550
communication: {frames: 80, mean_elements: 4868.0, mean_bytes: 20397.875, log2_volume: 12.249113452713729, mean_nonzero: 1863.9125,
  log2_l0: 10.864118419987404, mean_value_elements: 3860.8, log2_value_elements: 11.914684105328389}
