checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9296950632347659, '0.5': 0.8928668710567371, '0.7': 0.5797481049677251}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9127830395992552, '0.5': 0.8682398024594293, '0.7': 0.542921834380813}
  upper: {'0.3': 0.946962092028841, '0.5': 0.918440132155666, '0.7': 0.6191186097428593}
recall: {'0.3': 0.94140625, '0.5': 0.9073153409090909, '0.7': 0.6985085227272727}
true_positives: {'0.3': 2651, '0.5': 2555, '0.7': 1967}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3221
communication: {frames: 160, mean_elements: 5930.91875, mean_bytes: 24823.275, log2_volume: 12.534039892536187, mean_nonzero: 2997.7875,
  log2_l0: 11.549682405252153, mean_value_elements: 4776.6, log2_value_elements: 12.221768352976731}
