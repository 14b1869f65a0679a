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
ap: {'0.3': 0.9024719231106013, '0.5': 0.8657433070024825, '0.7': 0.5343034020728137}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.88681041784273, '0.5': 0.8418207861614422, '0.7': 0.4935966248738357}
  upper: {'0.3': 0.9184719191045204, '0.5': 0.8883309237659056, '0.7': 0.5779164066965938}
recall: {'0.3': 0.9186789772727273, '0.5': 0.8860085227272727, '0.7': 0.6431107954545454}
true_positives: {'0.3': 2587, '0.5': 2495, '0.7': 1811}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3186
communication: {frames: 160, mean_elements: 17315.91875, mean_bytes: 71743.275, log2_volume: 14.079811315794066, mean_nonzero: 9471.80625,
  log2_l0: 13.209423854963513, mean_value_elements: 15816.6, log2_value_elements: 13.949151885155473}
