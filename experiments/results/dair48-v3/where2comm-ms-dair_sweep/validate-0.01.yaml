checkpoint: /work/runs/dair48v3/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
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
ap: {'0.3': 0.9069756834084878, '0.5': 0.879502693160488, '0.7': 0.5883526418231875}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8793820695648346, '0.5': 0.8438397016923082, '0.7': 0.524633083921333}
  upper: {'0.3': 0.9434680054942186, '0.5': 0.9211794107907944, '0.7': 0.6428948706272933}
recall: {'0.3': 0.9232409381663113, '0.5': 0.8969438521677328, '0.7': 0.689410092395167}
true_positives: {'0.3': 1299, '0.5': 1262, '0.7': 970}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1564
communication: {frames: 80, mean_elements: 270042.3, mean_bytes: 1112901.6, log2_volume: 18.042825886232766, mean_nonzero: 161325.9,
  log2_l0: 17.29961854840439, mean_value_elements: 261859.2, log2_value_elements: 17.99843176687431}
