checkpoint: /work/runs/dair48/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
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
ap: {'0.3': 0.9236311515687645, '0.5': 0.8931629263934124, '0.7': 0.585962037028372}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9057140062375167, '0.5': 0.8722451409838933, '0.7': 0.5444129956657949}
  upper: {'0.3': 0.9419135321954131, '0.5': 0.9152238676919604, '0.7': 0.632743720256732}
recall: {'0.3': 0.9360795454545454, '0.5': 0.9080255681818182, '0.7': 0.6885653409090909}
true_positives: {'0.3': 2636, '0.5': 2557, '0.7': 1939}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3168
communication: {frames: 160, mean_elements: 7324.55625, mean_bytes: 30186.05, log2_volume: 12.83852564278854, mean_nonzero: 3053.8,
  log2_l0: 11.576389864656546, mean_value_elements: 7102.6, log2_value_elements: 12.794131523430085}
