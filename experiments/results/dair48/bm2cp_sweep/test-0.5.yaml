checkpoint: /work/runs/dair48/bm2cp-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9228451180979835, '0.5': 0.8798085302635457, '0.7': 0.5058343097867305}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9052811325455464, '0.5': 0.8585671367171026, '0.7': 0.46121917854952654}
  upper: {'0.3': 0.9400978506348425, '0.5': 0.9018716464532063, '0.7': 0.5548860697520087}
recall: {'0.3': 0.9339488636363636, '0.5': 0.8959517045454546, '0.7': 0.6303267045454546}
true_positives: {'0.3': 2630, '0.5': 2523, '0.7': 1775}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3209
communication: {frames: 160, mean_elements: 10985.74375, mean_bytes: 44857.075, log2_volume: 13.423344925060652, mean_nonzero: 3994.5625,
  log2_l0: 11.963821786903269, mean_value_elements: 9877.8, log2_value_elements: 13.269974042816665}
