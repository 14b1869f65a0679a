checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9250021577792247, '0.5': 0.9009735113603716, '0.7': 0.577040391557037}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9075131734556837, '0.5': 0.8805852810667062, '0.7': 0.5225716483633652}
  upper: {'0.3': 0.9436971089878984, '0.5': 0.9227653245407633, '0.7': 0.6331921479497363}
recall: {'0.3': 0.9364346590909091, '0.5': 0.9140625, '0.7': 0.6782670454545454}
true_positives: {'0.3': 2637, '0.5': 2574, '0.7': 1910}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3170
communication: {frames: 160, mean_elements: 7922.05625, mean_bytes: 33029.175, log2_volume: 12.95165922969507, mean_nonzero: 3448.3,
  log2_l0: 11.75166957813918, mean_value_elements: 6707.4, log2_value_elements: 12.71153792530263}
