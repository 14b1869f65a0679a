checkpoint: /work/runs/dair48/bm2cp-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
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
ap: {'0.3': 0.9091873078573064, '0.5': 0.8545240452426692, '0.7': 0.4907731194881423}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8842721149063898, '0.5': 0.8226895022853941, '0.7': 0.4450588994727893}
  upper: {'0.3': 0.9379991363074206, '0.5': 0.8917860081852813, '0.7': 0.5457998543382762}
recall: {'0.3': 0.923951670220327, '0.5': 0.8713574982231699, '0.7': 0.6076759061833689}
true_positives: {'0.3': 1300, '0.5': 1226, '0.7': 855}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1584
communication: {frames: 80, mean_elements: 49688.4625, mean_bytes: 201209.575, log2_volume: 15.600623281108577, mean_nonzero: 17256.375,
  log2_l0: 14.074841812850412, mean_value_elements: 48298.8, log2_value_elements: 15.559699724810178}
