checkpoint: /work/runs/dair48/where2comm-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9300030180423151, '0.5': 0.8961018724466236, '0.7': 0.48816047647999966}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9067525964504508, '0.5': 0.8691868556390074, '0.7': 0.43952230607642456}
  upper: {'0.3': 0.9514578922880482, '0.5': 0.9213206589228032, '0.7': 0.5384309201147662}
recall: {'0.3': 0.9396306818181818, '0.5': 0.9083806818181818, '0.7': 0.6171875}
true_positives: {'0.3': 2646, '0.5': 2558, '0.7': 1738}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3232
communication: {frames: 160, mean_elements: 370362.975, mean_bytes: 1496724.6, log2_volume: 18.498580354747233, mean_nonzero: 256997.31875,
  log2_l0: 17.97139378231411, mean_value_elements: 366544.8, log2_value_elements: 18.48363001328126}
