checkpoint: /work/runs/dair48v3/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.8931563103068203, '0.5': 0.8638402790271216, '0.7': 0.5585564316878149}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.860901866094957, '0.5': 0.8274186576619247, '0.7': 0.5111740119500419}
  upper: {'0.3': 0.9297233323273068, '0.5': 0.9079143769019252, '0.7': 0.6108661086618506}
recall: {'0.3': 0.9090262970859986, '0.5': 0.8820184790334044, '0.7': 0.6481876332622601}
true_positives: {'0.3': 1279, '0.5': 1241, '0.7': 912}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1537
communication: {frames: 80, mean_elements: 4320.2, mean_bytes: 18140.275, log2_volume: 12.07688238694186, mean_nonzero: 1650.45,
  log2_l0: 10.688643717772862, mean_value_elements: 3329.6, log2_value_elements: 11.701133154847973}
