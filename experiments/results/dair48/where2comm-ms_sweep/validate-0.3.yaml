checkpoint: /work/runs/dair48/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.8496654355092702, '0.5': 0.8054965997550075, '0.7': 0.4770281427849247}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.7999272623762698, '0.5': 0.7632934861389933, '0.7': 0.45233745236045897}
  upper: {'0.3': 0.9019585926050653, '0.5': 0.8522186150711689, '0.7': 0.5037827235500679}
recall: {'0.3': 0.8699360341151386, '0.5': 0.8287135749822317, '0.7': 0.5920398009950248}
true_positives: {'0.3': 1224, '0.5': 1166, '0.7': 833}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1510
communication: {frames: 80, mean_elements: 68.475, mean_bytes: 282.2, log2_volume: 6.097505455818015, mean_nonzero: 25.8375,
  log2_l0: 4.691394578538085, mean_value_elements: 66.4, log2_value_elements: 6.053111336459563}
