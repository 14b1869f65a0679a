checkpoint: /work/runs/dair48v3/bm2cp_lidar_only-ms-topk-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp_lidar_only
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
ap: {'0.3': 0.9011469030565632, '0.5': 0.8603266833053272, '0.7': 0.5786067631870799}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8748574535744145, '0.5': 0.8210374032512188, '0.7': 0.5215911697168957}
  upper: {'0.3': 0.9319286592767185, '0.5': 0.8991956119123092, '0.7': 0.6249723229389818}
recall: {'0.3': 0.9225302061122956, '0.5': 0.8827292110874201, '0.7': 0.6780383795309168}
true_positives: {'0.3': 1298, '0.5': 1242, '0.7': 954}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1603
communication: {frames: 80, mean_elements: 3616.3875, mean_bytes: 14903.9, log2_volume: 11.82033355709886, mean_nonzero: 1834.425,
  log2_l0: 10.841112206234127, mean_value_elements: 3506.8, log2_value_elements: 11.775939437740407}
