checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9250381665502068, '0.5': 0.9015081901020315, '0.7': 0.5801328391437843}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9078042951422599, '0.5': 0.8816076094922002, '0.7': 0.525529540210696}
  upper: {'0.3': 0.9427141763018396, '0.5': 0.9220984890566313, '0.7': 0.6384936824262354}
recall: {'0.3': 0.9364346590909091, '0.5': 0.9151278409090909, '0.7': 0.6796875}
true_positives: {'0.3': 2637, '0.5': 2577, '0.7': 1914}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3174
communication: {frames: 160, mean_elements: 6779.225, mean_bytes: 28319.325, log2_volume: 12.726904638766461, mean_nonzero: 2838.4625,
  log2_l0: 11.470893966411777, mean_value_elements: 5599.2, log2_value_elements: 12.451004997817993}
