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
ap: {'0.3': 0.9096692315181387, '0.5': 0.8789270395940749, '0.7': 0.5605596950622815}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.88231532561544, '0.5': 0.8479270721867274, '0.7': 0.49816009253527727}
  upper: {'0.3': 0.9444638967924834, '0.5': 0.9120753776758066, '0.7': 0.6223447528893867}
recall: {'0.3': 0.9260838663823738, '0.5': 0.8976545842217484, '0.7': 0.6666666666666666}
true_positives: {'0.3': 1303, '0.5': 1263, '0.7': 938}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1569
communication: {frames: 80, mean_elements: 13739.1375, mean_bytes: 56621.9, log2_volume: 13.746003818674215, mean_nonzero: 6099.5,
  log2_l0: 12.574475268799008, mean_value_elements: 13322.8, log2_value_elements: 13.70160969931576}
