checkpoint: /work/runs/dair48/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.918033851280756, '0.5': 0.8858925876577637, '0.7': 0.5295549708660741}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9010714710119075, '0.5': 0.8652885215555366, '0.7': 0.48395492821651653}
  upper: {'0.3': 0.9358289470410809, '0.5': 0.9072403083642658, '0.7': 0.582090647125845}
recall: {'0.3': 0.9289772727272727, '0.5': 0.9005681818181818, '0.7': 0.6516335227272727}
true_positives: {'0.3': 2616, '0.5': 2536, '0.7': 1835}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3118
communication: {frames: 160, mean_elements: 4611.74375, mean_bytes: 19386.675, log2_volume: 12.171096637011072, mean_nonzero: 1688.73125,
  log2_l0: 10.721724036044469, mean_value_elements: 3497.4, log2_value_elements: 11.772067092140295}
