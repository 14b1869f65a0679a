checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9035999287180966, '0.5': 0.8687680810337384, '0.7': 0.5477265203880737}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8760736579770508, '0.5': 0.8391009809819597, '0.7': 0.5230436554802661}
  upper: {'0.3': 0.9341823704547576, '0.5': 0.9016813734786415, '0.7': 0.5788623984230689}
recall: {'0.3': 0.9225302061122956, '0.5': 0.8891257995735607, '0.7': 0.6702203269367448}
true_positives: {'0.3': 1298, '0.5': 1251, '0.7': 943}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1593
communication: {frames: 80, mean_elements: 4815.2, mean_bytes: 20180.275, log2_volume: 12.233380006513967, mean_nonzero: 2348.0,
  log2_l0: 11.197216693110052, mean_value_elements: 3809.6, log2_value_elements: 11.895423810382972}
