checkpoint: /work/runs/dair48v2/bm2cp_lidar_only-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp_lidar_only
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
ap: {'0.3': 0.9217064042766618, '0.5': 0.8843775000437607, '0.7': 0.502787788945655}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9055010358186558, '0.5': 0.8665960272819111, '0.7': 0.46151954359720615}
  upper: {'0.3': 0.9391739902050286, '0.5': 0.9036713539540779, '0.7': 0.5469636673301617}
recall: {'0.3': 0.9325284090909091, '0.5': 0.9012784090909091, '0.7': 0.6392045454545454}
true_positives: {'0.3': 2626, '0.5': 2538, '0.7': 1800}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3103
communication: {frames: 160, mean_elements: 3540.69375, mean_bytes: 14591.95, log2_volume: 11.789816348819208, mean_nonzero: 1715.3125,
  log2_l0: 10.74425571886192, mean_value_elements: 3433.4, log2_value_elements: 11.745422229460754}
