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
ap: {'0.3': 0.829305371859715, '0.5': 0.7903941609107656, '0.7': 0.4580322640980975}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.7731333512202443, '0.5': 0.7314698438129902, '0.7': 0.41900569132099535}
  upper: {'0.3': 0.8882105850766311, '0.5': 0.8546282891752666, '0.7': 0.5039327040532374}
recall: {'0.3': 0.8521677327647477, '0.5': 0.814498933901919, '0.7': 0.582089552238806}
true_positives: {'0.3': 1199, '0.5': 1146, '0.7': 819}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1551
communication: {frames: 80, mean_elements: 31.35, mean_bytes: 129.2, log2_volume: 4.970393537914677, mean_nonzero: 10.2375,
  log2_l0: 3.3557915467536463, mean_value_elements: 30.4, log2_value_elements: 4.9259994185562235}
