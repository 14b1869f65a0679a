checkpoint: /work/runs/dair48/where2comm-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: validate
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9153197716442074, '0.5': 0.8588026017150313, '0.7': 0.4789317592167911}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8853958748507389, '0.5': 0.8221051895170455, '0.7': 0.41733855986591517}
  upper: {'0.3': 0.9471864345513167, '0.5': 0.893648601857324, '0.7': 0.5362122483757061}
recall: {'0.3': 0.9331911869225302, '0.5': 0.8805970149253731, '0.7': 0.6005685856432125}
true_positives: {'0.3': 1313, '0.5': 1239, '0.7': 845}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1607
communication: {frames: 80, mean_elements: 28007.5375, mean_bytes: 113185.1, log2_volume: 14.773527522807909, mean_nonzero: 11966.7875,
  log2_l0: 13.546748290406201, mean_value_elements: 27718.8, log2_value_elements: 14.758577181341938}
