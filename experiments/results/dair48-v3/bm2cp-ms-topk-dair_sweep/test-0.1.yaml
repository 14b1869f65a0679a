checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9289302876283236, '0.5': 0.891472898483322, '0.7': 0.5793823418452861}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9124484071873858, '0.5': 0.8667077500111579, '0.7': 0.543152074824777}
  upper: {'0.3': 0.9461417841248124, '0.5': 0.9165913229934588, '0.7': 0.6178416040249789}
recall: {'0.3': 0.9406960227272727, '0.5': 0.9058948863636364, '0.7': 0.6981534090909091}
true_positives: {'0.3': 2649, '0.5': 2551, '0.7': 1966}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3226
communication: {frames: 160, mean_elements: 5326.60625, mean_bytes: 22332.775, log2_volume: 12.379000923517268, mean_nonzero: 2619.2375,
  log2_l0: 11.35493116700705, mean_value_elements: 4190.6, log2_value_elements: 12.032941104971702}
