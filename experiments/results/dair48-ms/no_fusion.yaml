checkpoint: /work/runs/dair48/no_fusion-dair/checkpoints/step-00002880/model.safetensors
model: no_fusion
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: no_fusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8882121606520854, '0.5': 0.8430792176688359, '0.7': 0.4477986768279866}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.864593620851111, '0.5': 0.821788372777312, '0.7': 0.41415949267402447}
  upper: {'0.3': 0.9126694791477205, '0.5': 0.8685995039150934, '0.7': 0.48797051317473655}
recall: {'0.3': 0.9037642045454546, '0.5': 0.8643465909090909, '0.7': 0.5926846590909091}
true_positives: {'0.3': 2545, '0.5': 2434, '0.7': 1669}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3143
communication: {frames: 160, mean_elements: 0.0, mean_bytes: 0.0, log2_volume: 0.0, mean_nonzero: 0.0, log2_l0: 0.0, mean_value_elements: 0.0,
  log2_value_elements: 0.0}
