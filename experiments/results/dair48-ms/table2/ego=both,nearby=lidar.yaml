checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=lidar
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.925292219345571, '0.5': 0.901806448560201, '0.7': 0.578179465766166}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9082677839848047, '0.5': 0.8821879056580899, '0.7': 0.5265824127578754}
  upper: {'0.3': 0.9426074890852757, '0.5': 0.9215426760766169, '0.7': 0.6301818087888562}
recall: {'0.3': 0.9357244318181818, '0.5': 0.9144176136363636, '0.7': 0.6772017045454546}
true_positives: {'0.3': 2635, '0.5': 2575, '0.7': 1907}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3170
communication: {frames: 160, mean_elements: 5387.56875, mean_bytes: 22359.60625, log2_volume: 12.3954186590079, mean_nonzero: 2396.125,
  log2_l0: 11.226487456635263, mean_value_elements: 4824.2, log2_value_elements: 12.236074003887444}
