checkpoint: /work/runs/dair48v3/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9219458786465795, '0.5': 0.8855284609160501, '0.7': 0.5424832107819848}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9048094028480053, '0.5': 0.8681694119769161, '0.7': 0.49798716577162133}
  upper: {'0.3': 0.9404938530452965, '0.5': 0.9053598589759907, '0.7': 0.5845026742328783}
recall: {'0.3': 0.9339488636363636, '0.5': 0.90234375, '0.7': 0.6669034090909091}
true_positives: {'0.3': 2630, '0.5': 2541, '0.7': 1878}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3103
communication: {frames: 160, mean_elements: 5849.45, mean_bytes: 24487.525, log2_volume: 12.514085264986287, mean_nonzero: 2416.325,
  log2_l0: 11.238598797418852, mean_value_elements: 4697.6, log2_value_elements: 12.19770815795585}
