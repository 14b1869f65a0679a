checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=camera,nearby=lidar
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.4127436882753441, '0.5': 0.3720347580348018, '0.7': 0.1351093574907427}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.32786333200399453, '0.5': 0.2912991282186699, '0.7': 0.09956713222671384}
  upper: {'0.3': 0.4845329513428778, '0.5': 0.4361822195721194, '0.7': 0.17145635661561892}
recall: {'0.3': 0.4268465909090909, '0.5': 0.3934659090909091, '0.7': 0.2080965909090909}
true_positives: {'0.3': 1202, '0.5': 1108, '0.7': 586}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 1477
communication: {frames: 160, mean_elements: 5387.56875, mean_bytes: 22359.60625, log2_volume: 12.3954186590079, mean_nonzero: 2396.125,
  log2_l0: 11.226487456635263, mean_value_elements: 4824.2, log2_value_elements: 12.236074003887444}
