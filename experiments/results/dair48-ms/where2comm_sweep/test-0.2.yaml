checkpoint: /work/runs/dair48v2/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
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
ap: {'0.3': 0.8890147882278938, '0.5': 0.850247273291012, '0.7': 0.5245514295421165}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8703049046833748, '0.5': 0.8261192761347135, '0.7': 0.48575351955536866}
  upper: {'0.3': 0.9084205808681751, '0.5': 0.8761819140894973, '0.7': 0.5678525086807837}
recall: {'0.3': 0.90234375, '0.5': 0.8675426136363636, '0.7': 0.6413352272727273}
true_positives: {'0.3': 2541, '0.5': 2443, '0.7': 1806}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3115
communication: {frames: 160, mean_elements: 1097.25, mean_bytes: 4522.0, log2_volume: 10.099676554859643, mean_nonzero: 418.70625,
  log2_l0: 8.709794643025399, mean_value_elements: 1064.0, log2_value_elements: 10.055282435501189}
