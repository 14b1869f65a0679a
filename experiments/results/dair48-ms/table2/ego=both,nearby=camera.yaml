checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=camera
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8758838666885174, '0.5': 0.8460451887911721, '0.7': 0.500845308573288}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8559139805360887, '0.5': 0.821860468015771, '0.7': 0.4523224152004099}
  upper: {'0.3': 0.8956861363221932, '0.5': 0.8703892384585366, '0.7': 0.5516635595962425}
recall: {'0.3': 0.890625, '0.5': 0.86328125, '0.7': 0.6196732954545454}
true_positives: {'0.3': 2508, '0.5': 2431, '0.7': 1745}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3064
communication: {frames: 160, mean_elements: 3425.4875, mean_bytes: 14341.56875, log2_volume: 11.742093605226879, mean_nonzero: 1820.75625,
  log2_l0: 10.83032208207083, mean_value_elements: 2747.2, log2_value_elements: 11.423746229114771}
