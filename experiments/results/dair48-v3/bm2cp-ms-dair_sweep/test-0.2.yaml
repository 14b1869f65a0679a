checkpoint: /work/runs/dair48v3/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9211030306934118, '0.5': 0.8833095073967347, '0.7': 0.5409684227146132}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9040028308161006, '0.5': 0.8661525811968028, '0.7': 0.49798717488902555}
  upper: {'0.3': 0.9399928190964242, '0.5': 0.9030262472527345, '0.7': 0.5820547172032525}
recall: {'0.3': 0.9332386363636364, '0.5': 0.9002130681818182, '0.7': 0.6640625}
true_positives: {'0.3': 2628, '0.5': 2535, '0.7': 1870}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3106
communication: {frames: 160, mean_elements: 4859.24375, mean_bytes: 20406.675, log2_volume: 12.246516087583666, mean_nonzero: 1870.78125,
  log2_l0: 10.86942515911979, mean_value_elements: 3737.4, log2_value_elements: 11.867819262920214}
