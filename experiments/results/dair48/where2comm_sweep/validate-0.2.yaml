checkpoint: /work/runs/dair48/where2comm-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: validate
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.89234987484541, '0.5': 0.8323611218695908, '0.7': 0.46136609489040853}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8646039868586941, '0.5': 0.8005493304235246, '0.7': 0.4003210914530884}
  upper: {'0.3': 0.9244418792175829, '0.5': 0.8705568815834939, '0.7': 0.5207023422797014}
recall: {'0.3': 0.9147121535181236, '0.5': 0.8585643212508884, '0.7': 0.5849324804548686}
true_positives: {'0.3': 1287, '0.5': 1208, '0.7': 823}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1572
communication: {frames: 80, mean_elements: 3541.7125, mean_bytes: 14312.9, log2_volume: 11.790231390128945, mean_nonzero: 1245.2,
  log2_l0: 10.282161766581817, mean_value_elements: 3505.2, log2_value_elements: 11.775281048662972}
