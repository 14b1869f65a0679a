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
ap: {'0.3': 0.9042714903633251, '0.5': 0.8768200094547456, '0.7': 0.5789492543263057}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8759116661804397, '0.5': 0.8477433270144502, '0.7': 0.5165575823381818}
  upper: {'0.3': 0.9345870953107903, '0.5': 0.9102432843328692, '0.7': 0.6374002050842225}
recall: {'0.3': 0.9182658137882018, '0.5': 0.8941009239516702, '0.7': 0.6716417910447762}
true_positives: {'0.3': 1292, '0.5': 1258, '0.7': 945}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1600
communication: {frames: 80, mean_elements: 7352.9, mean_bytes: 30638.675, log2_volume: 12.844097648958984, mean_nonzero: 3179.625,
  log2_l0: 11.63464091100755, mean_value_elements: 6270.4, log2_value_elements: 12.614341762714847}
