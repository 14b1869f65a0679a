checkpoint: /work/runs/dair48v3/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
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
ap: {'0.3': 0.8754391759830984, '0.5': 0.8360574175569029, '0.7': 0.5069077780459541}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.833906292819445, '0.5': 0.7908208798221287, '0.7': 0.458568700370586}
  upper: {'0.3': 0.923665213995857, '0.5': 0.8904324612031985, '0.7': 0.5576862396972021}
recall: {'0.3': 0.8962331201137171, '0.5': 0.8578535891968728, '0.7': 0.6183368869936035}
true_positives: {'0.3': 1261, '0.5': 1207, '0.7': 870}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1599
communication: {frames: 80, mean_elements: 2741.8875, mean_bytes: 11299.9, log2_volume: 11.420953663028783, mean_nonzero: 1062.15,
  log2_l0: 10.052771806900939, mean_value_elements: 2658.8, log2_value_elements: 11.376559543670329}
