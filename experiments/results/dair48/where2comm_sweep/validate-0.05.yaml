checkpoint: /work/runs/dair48/where2comm-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: validate
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9167406282865742, '0.5': 0.8596257095451736, '0.7': 0.48014072540020064}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8864909509948653, '0.5': 0.822547289557116, '0.7': 0.4193383684350335}
  upper: {'0.3': 0.947323746893787, '0.5': 0.8943771422875276, '0.7': 0.5377127383100232}
recall: {'0.3': 0.9331911869225302, '0.5': 0.8805970149253731, '0.7': 0.6027007818052594}
true_positives: {'0.3': 1313, '0.5': 1239, '0.7': 848}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1594
communication: {frames: 80, mean_elements: 52715.8625, mean_bytes: 213037.3, log2_volume: 15.685949521804076, mean_nonzero: 25890.425,
  log2_l0: 14.66013102730427, mean_value_elements: 52172.4, log2_value_elements: 15.670999180338104}
