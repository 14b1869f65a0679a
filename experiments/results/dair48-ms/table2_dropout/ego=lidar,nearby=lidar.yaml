checkpoint: /work/runs/dair48v2/bm2cp_dropout-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=lidar,nearby=lidar
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9189603907064254, '0.5': 0.8728173132242585, '0.7': 0.5216460794611241}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8994834020979385, '0.5': 0.8483652106932559, '0.7': 0.46722959685947996}
  upper: {'0.3': 0.9381575558708997, '0.5': 0.896719874916614, '0.7': 0.5814380027426175}
recall: {'0.3': 0.9343039772727273, '0.5': 0.8916903409090909, '0.7': 0.6317471590909091}
true_positives: {'0.3': 2631, '0.5': 2511, '0.7': 1779}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3249
communication: {frames: 160, mean_elements: 3783.0375, mean_bytes: 15590.7, log2_volume: 11.885329362079217, mean_nonzero: 2037.9625,
  log2_l0: 10.992911789766511, mean_value_elements: 3668.4, log2_value_elements: 11.840935242720764}
