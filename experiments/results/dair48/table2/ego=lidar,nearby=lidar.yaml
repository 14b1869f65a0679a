checkpoint: /work/runs/dair48/bm2cp-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=lidar,nearby=lidar
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9255443812163509, '0.5': 0.8844457663346846, '0.7': 0.5023089078905651}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9054235690606691, '0.5': 0.8619139398208201, '0.7': 0.4561499296344746}
  upper: {'0.3': 0.9440367873015989, '0.5': 0.9074541569708745, '0.7': 0.5528989737735696}
recall: {'0.3': 0.9371448863636364, '0.5': 0.9012784090909091, '0.7': 0.6242897727272727}
true_positives: {'0.3': 2639, '0.5': 2538, '0.7': 1758}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3242
communication: {frames: 160, mean_elements: 10219.55625, mean_bytes: 41299.65, log2_volume: 13.319044932985124, mean_nonzero: 4219.14375,
  log2_l0: 12.04273452696672, mean_value_elements: 10114.2, log2_value_elements: 13.304094591519151}
