checkpoint: /work/runs/dair48v3/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.8925025670139639, '0.5': 0.8638924814115257, '0.7': 0.5579236803859768}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8604477445174389, '0.5': 0.8268669925867064, '0.7': 0.5103358458525478}
  upper: {'0.3': 0.9298441963993177, '0.5': 0.9085058520909154, '0.7': 0.6102833845660877}
recall: {'0.3': 0.908315565031983, '0.5': 0.8820184790334044, '0.7': 0.6467661691542289}
true_positives: {'0.3': 1278, '0.5': 1241, '0.7': 910}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1536
communication: {frames: 80, mean_elements: 4655.15, mean_bytes: 19520.675, log2_volume: 12.184611940259167, mean_nonzero: 1832.0125,
  log2_l0: 10.839213631779526, mean_value_elements: 3654.4, log2_value_elements: 11.83541884047548}
