checkpoint: /work/runs/dair48/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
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
ap: {'0.3': 0.9169911039358234, '0.5': 0.8850872732560334, '0.7': 0.5279423474977242}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8995426316055514, '0.5': 0.8643971154361665, '0.7': 0.483782647403189}
  upper: {'0.3': 0.9347051881380802, '0.5': 0.9065612759892191, '0.7': 0.5785763423412602}
recall: {'0.3': 0.9279119318181818, '0.5': 0.8995028409090909, '0.7': 0.6505681818181818}
true_positives: {'0.3': 2613, '0.5': 2533, '0.7': 1832}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3108
communication: {frames: 160, mean_elements: 5352.59375, mean_bytes: 22439.875, log2_volume: 12.386022444114648, mean_nonzero: 2065.85,
  log2_l0: 11.012519789536682, mean_value_elements: 4215.8, log2_value_elements: 12.04159071097016}
