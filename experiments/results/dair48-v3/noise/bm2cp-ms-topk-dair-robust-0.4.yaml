checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion + pose-corrected (lidar boxes)
noise_xy_std: 0.4
noise_yaw_std_deg: 0.4
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: true
pose_boxes: lidar
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9276873857799475, '0.5': 0.8883472866785276, '0.7': 0.5590393002444184}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9091375071280564, '0.5': 0.8641858705918665, '0.7': 0.5258041431320649}
  upper: {'0.3': 0.9459550799549562, '0.5': 0.9134682782596059, '0.7': 0.5955276786174348}
recall: {'0.3': 0.9392755681818182, '0.5': 0.9037642045454546, '0.7': 0.6779119318181818}
true_positives: {'0.3': 2645, '0.5': 2545, '0.7': 1909}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3216
communication: {frames: 160, mean_elements: 19448.94375, mean_bytes: 80524.85625, log2_volume: 14.247404185762697, mean_nonzero: 10839.675,
  log2_l0: 13.404033881359569, mean_value_elements: 17814.6, log2_value_elements: 14.120772469841036}
pose_errors: {collaborators: 160, xy_error_before_m: 0.5116782630214518, yaw_error_before_deg: 0.3489470096933688, xy_error_after_m: 0.2552151611590635,
  yaw_error_after_deg: 0.2755820025491744}
