checkpoint: /work/runs/dair48/bm2cp-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=camera
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8901906395531034, '0.5': 0.848847267073153, '0.7': 0.4728852332756289}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8688584491921971, '0.5': 0.8272256666589421, '0.7': 0.4252465925785183}
  upper: {'0.3': 0.9113416062048668, '0.5': 0.8732605582089529, '0.7': 0.5268198914017921}
recall: {'0.3': 0.9030539772727273, '0.5': 0.8668323863636364, '0.7': 0.6104403409090909}
true_positives: {'0.3': 2543, '0.5': 2441, '0.7': 1719}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3037
communication: {frames: 160, mean_elements: 1692.78125, mean_bytes: 7112.71875, log2_volume: 10.725179837381539, mean_nonzero: 578.95,
  log2_l0: 9.177294947545626, mean_value_elements: 1089.0, log2_value_elements: 10.088788238716907}
