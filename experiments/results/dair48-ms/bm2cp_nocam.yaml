checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=lidar,nearby=lidar
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9253176174717077, '0.5': 0.900641484810875, '0.7': 0.5750207497423364}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9078573683855393, '0.5': 0.8802104168418631, '0.7': 0.5240954084749178}
  upper: {'0.3': 0.9426498160719528, '0.5': 0.9213993708446913, '0.7': 0.6262285759953874}
recall: {'0.3': 0.9360795454545454, '0.5': 0.9129971590909091, '0.7': 0.6747159090909091}
true_positives: {'0.3': 2636, '0.5': 2571, '0.7': 1900}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3179
communication: {frames: 160, mean_elements: 4974.95625, mean_bytes: 20502.85, log2_volume: 12.280468123245898, mean_nonzero: 2396.125,
  log2_l0: 11.226487456635263, mean_value_elements: 4824.2, log2_value_elements: 12.236074003887444}
