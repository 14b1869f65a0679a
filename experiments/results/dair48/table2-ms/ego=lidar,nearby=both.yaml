checkpoint: /work/runs/dair48/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=lidar,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9181424354593619, '0.5': 0.8864859945944285, '0.7': 0.5219190568967575}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9000997824318182, '0.5': 0.8658453212259614, '0.7': 0.4786846976927771}
  upper: {'0.3': 0.9360500388824622, '0.5': 0.9087383008736275, '0.7': 0.5697874076182412}
recall: {'0.3': 0.9289772727272727, '0.5': 0.9005681818181818, '0.7': 0.6477272727272727}
true_positives: {'0.3': 2616, '0.5': 2536, '0.7': 1824}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3104
communication: {frames: 160, mean_elements: 18728.4125, mean_bytes: 77408.16875, log2_volume: 14.19294099533748, mean_nonzero: 10165.625,
  log2_l0: 13.311411296815857, mean_value_elements: 17586.4, log2_value_elements: 14.102172567663713}
