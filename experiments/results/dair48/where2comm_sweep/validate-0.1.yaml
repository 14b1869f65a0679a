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
ap: {'0.3': 0.9093378627812438, '0.5': 0.8534257130151899, '0.7': 0.47648926182198975}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.882023647219415, '0.5': 0.8180896853617896, '0.7': 0.41558620739925267}
  upper: {'0.3': 0.941086854992842, '0.5': 0.8877750201966401, '0.7': 0.5351575573128066}
recall: {'0.3': 0.9303482587064676, '0.5': 0.8784648187633263, '0.7': 0.5998578535891969}
true_positives: {'0.3': 1309, '0.5': 1236, '0.7': 844}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1612
communication: {frames: 80, mean_elements: 16023.1875, mean_bytes: 64753.5, log2_volume: 13.967873551828697, mean_nonzero: 6228.5875,
  log2_l0: 12.604689315039522, mean_value_elements: 15858.0, log2_value_elements: 13.952923210362727}
