checkpoint: /work/runs/dair48v2/bm2cp_dropout-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=camera,nearby=lidar
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.45037299664525576, '0.5': 0.396224276577573, '0.7': 0.20218652617645205}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.35965043925456835, '0.5': 0.3110137205320532, '0.7': 0.15072188210519605}
  upper: {'0.3': 0.5295657392913203, '0.5': 0.4694352943224692, '0.7': 0.2539245720505216}
recall: {'0.3': 0.4705255681818182, '0.5': 0.42223011363636365, '0.7': 0.2610085227272727}
true_positives: {'0.3': 1325, '0.5': 1189, '0.7': 735}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 1833
communication: {frames: 160, mean_elements: 4195.65, mean_bytes: 17447.45625, log2_volume: 12.034678618362577, mean_nonzero: 2037.9625,
  log2_l0: 10.992911789766511, mean_value_elements: 3668.4, log2_value_elements: 11.840935242720764}
