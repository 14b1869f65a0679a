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
ap: {'0.3': 0.8471982507698563, '0.5': 0.8078169046535537, '0.7': 0.4810503082464327}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.7956190853937004, '0.5': 0.7518086331938584, '0.7': 0.43460118981132145}
  upper: {'0.3': 0.9037467029100301, '0.5': 0.8688559945840023, '0.7': 0.5337501708458062}
recall: {'0.3': 0.8685145700071073, '0.5': 0.830135039090263, '0.7': 0.5970149253731343}
true_positives: {'0.3': 1222, '0.5': 1168, '0.7': 840}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1564
communication: {frames: 80, mean_elements: 990.4125, mean_bytes: 4081.7, log2_volume: 9.951885712701507, mean_nonzero: 367.7375,
  log2_l0: 8.522532492520622, mean_value_elements: 960.4, log2_value_elements: 9.907491593343053}
