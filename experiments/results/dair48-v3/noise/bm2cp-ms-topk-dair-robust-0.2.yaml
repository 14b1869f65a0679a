checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion + pose-corrected (lidar boxes)
noise_xy_std: 0.2
noise_yaw_std_deg: 0.2
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: true
pose_boxes: lidar
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9282367578692348, '0.5': 0.8901698619165306, '0.7': 0.5664961827372983}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9109538013493992, '0.5': 0.8652333464931151, '0.7': 0.5339002709527558}
  upper: {'0.3': 0.9462840265646678, '0.5': 0.9161754697311538, '0.7': 0.6043395309107502}
recall: {'0.3': 0.9396306818181818, '0.5': 0.9051846590909091, '0.7': 0.68359375}
true_positives: {'0.3': 2646, '0.5': 2549, '0.7': 1925}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3217
communication: {frames: 160, mean_elements: 19447.38125, mean_bytes: 80518.29375, log2_volume: 14.247288277074531, mean_nonzero: 10839.11875,
  log2_l0: 13.4039598459565, mean_value_elements: 17813.4, log2_value_elements: 14.120675285937942}
pose_errors: {collaborators: 160, xy_error_before_m: 0.2558391315107259, yaw_error_before_deg: 0.17447350484668328, xy_error_after_m: 0.1721091068322025,
  yaw_error_after_deg: 0.19165071168150705}
