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
ap: {'0.3': 0.9062533162357608, '0.5': 0.8788250609763274, '0.7': 0.5885908043548451}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8776298505547604, '0.5': 0.8428125235156415, '0.7': 0.5269973226479967}
  upper: {'0.3': 0.9430183913532046, '0.5': 0.9210151438284946, '0.7': 0.6412931496235144}
recall: {'0.3': 0.9225302061122956, '0.5': 0.8962331201137171, '0.7': 0.689410092395167}
true_positives: {'0.3': 1298, '0.5': 1261, '0.7': 970}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1565
communication: {frames: 80, mean_elements: 230570.175, mean_bytes: 950228.6, log2_volume: 17.814846382212252, mean_nonzero: 136278.3125,
  log2_l0: 17.056196462565197, mean_value_elements: 223583.2, log2_value_elements: 17.770452262853798}
