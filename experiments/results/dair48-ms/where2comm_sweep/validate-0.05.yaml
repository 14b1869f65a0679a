checkpoint: /work/runs/dair48v2/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9146347812486251, '0.5': 0.8841063251511226, '0.7': 0.577076761122464}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8889457731904928, '0.5': 0.8561933669556405, '0.7': 0.5144920218315908}
  upper: {'0.3': 0.9459324169648324, '0.5': 0.914179704495574, '0.7': 0.6343310029799448}
recall: {'0.3': 0.929637526652452, '0.5': 0.9019189765458422, '0.7': 0.6780383795309168}
true_positives: {'0.3': 1308, '0.5': 1269, '0.7': 954}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1588
communication: {frames: 80, mean_elements: 27634.2, mean_bytes: 113886.4, log2_volume: 14.754167227211394, mean_nonzero: 12951.85,
  log2_l0: 13.660870562032859, mean_value_elements: 26796.8, log2_value_elements: 14.70977310785294}
