checkpoint: /work/runs/dair48v3/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9215241640961902, '0.5': 0.8854225294897629, '0.7': 0.5424357496460305}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9042626729746832, '0.5': 0.8681144160964531, '0.7': 0.4982199755723872}
  upper: {'0.3': 0.940378447897856, '0.5': 0.9052302184028694, '0.7': 0.5850149256355729}
recall: {'0.3': 0.93359375, '0.5': 0.90234375, '0.7': 0.6669034090909091}
true_positives: {'0.3': 2629, '0.5': 2541, '0.7': 1878}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3106
communication: {frames: 160, mean_elements: 5442.51875, mean_bytes: 22810.475, log2_volume: 12.410058757307157, mean_nonzero: 2188.5,
  log2_l0: 11.095726668639047, mean_value_elements: 4303.0, log2_value_elements: 12.07112712494831}
