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
ap: {'0.3': 0.9054395309434966, '0.5': 0.8744845729938977, '0.7': 0.5376923811718267}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8758046917675297, '0.5': 0.8445629342622382, '0.7': 0.4840893894812846}
  upper: {'0.3': 0.9405801126282585, '0.5': 0.9081478850032827, '0.7': 0.5925185975058815}
recall: {'0.3': 0.9232409381663113, '0.5': 0.8948116560056859, '0.7': 0.6460554371002132}
true_positives: {'0.3': 1299, '0.5': 1259, '0.7': 909}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1570
communication: {frames: 80, mean_elements: 7217.925, mean_bytes: 29746.6, log2_volume: 12.8173684372225, mean_nonzero: 3038.4125,
  log2_l0: 11.56910203050796, mean_value_elements: 6999.2, log2_value_elements: 12.772974317864048}
