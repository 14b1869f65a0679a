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
ap: {'0.3': 0.9258932424430164, '0.5': 0.8826988209132336, '0.7': 0.50481087090362}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9098747173500858, '0.5': 0.8618624711939585, '0.7': 0.46042427343211145}
  upper: {'0.3': 0.9429699588217613, '0.5': 0.9048853054375666, '0.7': 0.5533435624528791}
recall: {'0.3': 0.9371448863636364, '0.5': 0.8991477272727273, '0.7': 0.6292613636363636}
true_positives: {'0.3': 2639, '0.5': 2532, '0.7': 1772}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3226
communication: {frames: 160, mean_elements: 13387.70625, mean_bytes: 54563.975, log2_volume: 13.708621180747958, mean_nonzero: 4912.375,
  log2_l0: 12.2622049817688, mean_value_elements: 12255.0, log2_value_elements: 13.581082863754203}
