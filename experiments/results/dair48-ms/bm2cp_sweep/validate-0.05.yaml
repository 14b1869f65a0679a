checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9034800035713055, '0.5': 0.8760835332103054, '0.7': 0.5785326675966153}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8749456870738577, '0.5': 0.8468325662501828, '0.7': 0.5165625211518194}
  upper: {'0.3': 0.9342478350551852, '0.5': 0.9096740692558587, '0.7': 0.6370478977723518}
recall: {'0.3': 0.9175550817341862, '0.5': 0.8933901918976546, '0.7': 0.6709310589907604}
true_positives: {'0.3': 1291, '0.5': 1257, '0.7': 944}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1598
communication: {frames: 80, mean_elements: 8147.375, mean_bytes: 33912.875, log2_volume: 12.992119597442004, mean_nonzero: 3626.4625,
  log2_l0: 11.824347215233967, mean_value_elements: 7040.8, log2_value_elements: 12.781523646828727}
