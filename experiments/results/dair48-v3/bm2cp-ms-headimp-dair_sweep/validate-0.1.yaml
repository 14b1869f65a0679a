checkpoint: /work/runs/dair48v3/bm2cp-ms-headimp-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.8573156970535625, '0.5': 0.8171758905453795, '0.7': 0.5044361879001824}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8165672629346709, '0.5': 0.7722445547840725, '0.7': 0.4610715889527591}
  upper: {'0.3': 0.9019980775997329, '0.5': 0.869129208159192, '0.7': 0.5497245629782733}
recall: {'0.3': 0.8749111584932481, '0.5': 0.837953091684435, '0.7': 0.6090973702914001}
true_positives: {'0.3': 1231, '0.5': 1179, '0.7': 857}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1529
communication: {frames: 80, mean_elements: 2445.8, mean_bytes: 10415.475, log2_volume: 11.256090720087002, mean_nonzero: 823.7375,
  log2_l0: 9.686040857543562, mean_value_elements: 1512.0, log2_value_elements: 10.562242424221072}
