checkpoint: /work/runs/dair48v3/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.932333716623025, '0.5': 0.9078158283099131, '0.7': 0.5894507671574858}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9135798923203662, '0.5': 0.8895705018439518, '0.7': 0.5423685087126614}
  upper: {'0.3': 0.9515642477510365, '0.5': 0.926726304096221, '0.7': 0.6413675494880188}
recall: {'0.3': 0.9417613636363636, '0.5': 0.9186789772727273, '0.7': 0.6967329545454546}
true_positives: {'0.3': 2652, '0.5': 2587, '0.7': 1962}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3106
communication: {frames: 160, mean_elements: 158073.09375, mean_bytes: 651452.75, log2_volume: 17.27023229616916, mean_nonzero: 92653.1375,
  log2_l0: 16.49955221040588, mean_value_elements: 153283.0, log2_value_elements: 17.225838176810708}
