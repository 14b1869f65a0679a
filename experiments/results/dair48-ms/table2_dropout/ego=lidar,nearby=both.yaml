checkpoint: /work/runs/dair48v2/bm2cp_dropout-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=lidar,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9198780209072563, '0.5': 0.8738712188325957, '0.7': 0.5334341473978225}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.900255320426105, '0.5': 0.8502718258612227, '0.7': 0.47610547006319476}
  upper: {'0.3': 0.9381709259929343, '0.5': 0.8975209922183399, '0.7': 0.5943886117488123}
recall: {'0.3': 0.9353693181818182, '0.5': 0.8927556818181818, '0.7': 0.6413352272727273}
true_positives: {'0.3': 2634, '0.5': 2514, '0.7': 1806}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3236
communication: {frames: 160, mean_elements: 19299.93125, mean_bytes: 79763.51875, log2_volume: 14.236308087899763, mean_nonzero: 10718.50625,
  log2_l0: 13.387816242819532, mean_value_elements: 18140.6, log2_value_elements: 14.146934553316063}
