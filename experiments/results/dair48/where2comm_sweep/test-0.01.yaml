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
ap: {'0.3': 0.9300907389683628, '0.5': 0.8966686773582584, '0.7': 0.488118807913668}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9065607646822247, '0.5': 0.8691263590176893, '0.7': 0.43918019113751827}
  upper: {'0.3': 0.9518098383802825, '0.5': 0.9214980675600168, '0.7': 0.538316831265923}
recall: {'0.3': 0.9389204545454546, '0.5': 0.9083806818181818, '0.7': 0.6171875}
true_positives: {'0.3': 2644, '0.5': 2558, '0.7': 1738}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3191
communication: {frames: 160, mean_elements: 652240.125, mean_bytes: 2635857.0, log2_volume: 19.315043671055044, mean_nonzero: 416790.93125,
  log2_l0: 18.668964361499036, mean_value_elements: 645516.0, log2_value_elements: 19.300093329589075}
