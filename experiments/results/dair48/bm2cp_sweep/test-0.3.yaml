checkpoint: /work/runs/dair48/bm2cp-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9243774783566616, '0.5': 0.8813331348935948, '0.7': 0.5049527634458139}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9076662974147526, '0.5': 0.8601860925212157, '0.7': 0.46078170846466293}
  upper: {'0.3': 0.9415988326570418, '0.5': 0.9036248456184922, '0.7': 0.5537764707383248}
recall: {'0.3': 0.9353693181818182, '0.5': 0.8973721590909091, '0.7': 0.6296164772727273}
true_positives: {'0.3': 2634, '0.5': 2527, '0.7': 1773}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3216
communication: {frames: 160, mean_elements: 11844.8, mean_bytes: 48328.725, log2_volume: 13.531966218360251, mean_nonzero: 4322.325,
  log2_l0: 12.07759183864114, mean_value_elements: 10728.0, log2_value_elements: 13.389093521904474}
