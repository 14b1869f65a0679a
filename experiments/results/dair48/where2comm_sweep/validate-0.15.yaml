checkpoint: /work/runs/dair48/where2comm-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: validate
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9076049110746951, '0.5': 0.849389633716817, '0.7': 0.47216985480319257}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8803687695710413, '0.5': 0.814389303966591, '0.7': 0.41100703693100754}
  upper: {'0.3': 0.9389294956925532, '0.5': 0.8862639164682845, '0.7': 0.5305586325175207}
recall: {'0.3': 0.929637526652452, '0.5': 0.8756218905472637, '0.7': 0.595593461265103}
true_positives: {'0.3': 1308, '0.5': 1232, '0.7': 838}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1600
communication: {frames: 80, mean_elements: 7838.8125, mean_bytes: 31678.5, log2_volume: 12.936419401997382, mean_nonzero: 2858.175,
  log2_l0: 11.480878536961054, mean_value_elements: 7758.0, log2_value_elements: 12.921469060531411}
