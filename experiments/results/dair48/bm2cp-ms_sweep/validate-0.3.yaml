checkpoint: /work/runs/dair48/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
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
ap: {'0.3': 0.8956627717182495, '0.5': 0.8645394690525112, '0.7': 0.5170972598805038}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8692275851356134, '0.5': 0.839940027454772, '0.7': 0.4412289585733721}
  upper: {'0.3': 0.9262771339450252, '0.5': 0.893384608540821, '0.7': 0.5930959190504911}
recall: {'0.3': 0.9097370291400142, '0.5': 0.8827292110874201, '0.7': 0.6325515280739161}
true_positives: {'0.3': 1280, '0.5': 1242, '0.7': 890}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1550
communication: {frames: 80, mean_elements: 4375.475, mean_bytes: 18368.075, log2_volume: 12.095223928566183, mean_nonzero: 1616.5375,
  log2_l0: 10.658691259763893, mean_value_elements: 3383.2, log2_value_elements: 11.72417275014144}
