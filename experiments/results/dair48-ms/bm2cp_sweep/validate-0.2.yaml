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
ap: {'0.3': 0.9048910415156808, '0.5': 0.8761198090842544, '0.7': 0.5795924124355691}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8765024513204938, '0.5': 0.8468485190258713, '0.7': 0.5169839214419986}
  upper: {'0.3': 0.934961482646325, '0.5': 0.9096786944534083, '0.7': 0.6374687364135363}
recall: {'0.3': 0.9189765458422174, '0.5': 0.8933901918976546, '0.7': 0.6730632551528074}
true_positives: {'0.3': 1293, '0.5': 1257, '0.7': 947}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1602
communication: {frames: 80, mean_elements: 6742.8125, mean_bytes: 28124.375, log2_volume: 12.71913476530581, mean_nonzero: 2846.675,
  log2_l0: 11.475062077126653, mean_value_elements: 5678.8, log2_value_elements: 12.471370387463935}
