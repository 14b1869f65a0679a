checkpoint: /work/runs/dair48v3/bm2cp-ms-headimp-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.8926998287333788, '0.5': 0.8578428184809529, '0.7': 0.5172116001467982}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8720613530113402, '0.5': 0.8328220410008438, '0.7': 0.47884068608246777}
  upper: {'0.3': 0.912086342049807, '0.5': 0.8818277274637792, '0.7': 0.5629049579471747}
recall: {'0.3': 0.9090909090909091, '0.5': 0.87890625, '0.7': 0.6342329545454546}
true_positives: {'0.3': 2560, '0.5': 2475, '0.7': 1786}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3160
communication: {frames: 160, mean_elements: 1834.5875, mean_bytes: 7941.425, log2_volume: 10.841239999717686, mean_nonzero: 398.9625,
  log2_l0: 8.640109338210978, mean_value_elements: 804.4, log2_value_elements: 9.65176927141799}
