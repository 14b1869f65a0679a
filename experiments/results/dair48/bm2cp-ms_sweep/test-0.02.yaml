checkpoint: /work/runs/dair48/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9168271094503564, '0.5': 0.8854620822004908, '0.7': 0.5244625342719232}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8995305794355389, '0.5': 0.8645725691989306, '0.7': 0.479257901987811}
  upper: {'0.3': 0.9341711985894855, '0.5': 0.9070059464102325, '0.7': 0.5762576008114837}
recall: {'0.3': 0.9275568181818182, '0.5': 0.8995028409090909, '0.7': 0.6498579545454546}
true_positives: {'0.3': 2612, '0.5': 2533, '0.7': 1830}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3106
communication: {frames: 160, mean_elements: 6483.05, mean_bytes: 27098.725, log2_volume: 12.66245698429266, mean_nonzero: 2682.475,
  log2_l0: 11.389349010147486, mean_value_elements: 5312.0, log2_value_elements: 12.375039431346925}
