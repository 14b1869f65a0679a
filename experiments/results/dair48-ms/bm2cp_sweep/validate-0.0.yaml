checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9044612163338641, '0.5': 0.8771052271926572, '0.7': 0.5830643345533322}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8755405786278423, '0.5': 0.8475954929038839, '0.7': 0.5209788540261564}
  upper: {'0.3': 0.935415172404285, '0.5': 0.910474491498422, '0.7': 0.6390458711663037}
recall: {'0.3': 0.9182658137882018, '0.5': 0.8941009239516702, '0.7': 0.673773987206823}
true_positives: {'0.3': 1292, '0.5': 1258, '0.7': 948}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1595
communication: {frames: 80, mean_elements: 19199.075, mean_bytes: 79459.275, log2_volume: 14.228749183982348, mean_nonzero: 10000.5,
  log2_l0: 13.287784512498185, mean_value_elements: 17757.6, log2_value_elements: 14.11614898927408}
