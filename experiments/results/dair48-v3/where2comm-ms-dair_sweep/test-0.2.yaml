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
ap: {'0.3': 0.8777803526299959, '0.5': 0.8448191942846544, '0.7': 0.48843135475111715}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.856799701829381, '0.5': 0.8202319984778096, '0.7': 0.4477480182645169}
  upper: {'0.3': 0.900369158876793, '0.5': 0.8710331243280259, '0.7': 0.5369841820643882}
recall: {'0.3': 0.8924005681818182, '0.5': 0.8615056818181818, '0.7': 0.6200284090909091}
true_positives: {'0.3': 2513, '0.5': 2426, '0.7': 1746}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3072
communication: {frames: 160, mean_elements: 853.875, mean_bytes: 3519.0, log2_volume: 9.737881076857779, mean_nonzero: 313.34375,
  log2_l0: 8.291602406982822, mean_value_elements: 828.0, log2_value_elements: 9.693486957499326}
