checkpoint: /work/runs/dair48/bm2cp-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=lidar
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9252393860314003, '0.5': 0.8820103733889388, '0.7': 0.5067867732087883}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9071352687184256, '0.5': 0.8597408974662658, '0.7': 0.4612238291780696}
  upper: {'0.3': 0.9435505098955257, '0.5': 0.9063217160761439, '0.7': 0.5574941283113751}
recall: {'0.3': 0.9364346590909091, '0.5': 0.8984375, '0.7': 0.6313920454545454}
true_positives: {'0.3': 2637, '0.5': 2530, '0.7': 1778}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3219
communication: {frames: 160, mean_elements: 10632.16875, mean_bytes: 43156.40625, log2_volume: 13.37614828740034, mean_nonzero: 4219.14375,
  log2_l0: 12.04273452696672, mean_value_elements: 10114.2, log2_value_elements: 13.304094591519151}
