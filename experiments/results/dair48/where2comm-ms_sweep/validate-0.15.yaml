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
ap: {'0.3': 0.8957293009289964, '0.5': 0.8569515699194059, '0.7': 0.5089298834921689}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8637088456026311, '0.5': 0.826166526316642, '0.7': 0.46838519276229457}
  upper: {'0.3': 0.9322397483058501, '0.5': 0.8949251411974185, '0.7': 0.5467250152191234}
recall: {'0.3': 0.9154228855721394, '0.5': 0.8791755508173419, '0.7': 0.6183368869936035}
true_positives: {'0.3': 1288, '0.5': 1237, '0.7': 870}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1561
communication: {frames: 80, mean_elements: 3394.05, mean_bytes: 13987.6, log2_volume: 11.728792102996024, mean_nonzero: 1361.2875,
  log2_l0: 10.410756076721883, mean_value_elements: 3291.2, log2_value_elements: 11.684397983637572}
