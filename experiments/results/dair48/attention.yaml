checkpoint: /work/runs/dair48/attention-dair/checkpoints/step-00002880/model.safetensors
model: attention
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
ap: {'0.3': 0.9339911870304489, '0.5': 0.889939540884862, '0.7': 0.5331900700749079}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.915404256917433, '0.5': 0.8732251391959864, '0.7': 0.4878682202852765}
  upper: {'0.3': 0.9513178941338799, '0.5': 0.9082133624992769, '0.7': 0.586220692213516}
recall: {'0.3': 0.9442471590909091, '0.5': 0.9048295454545454, '0.7': 0.6512784090909091}
true_positives: {'0.3': 2659, '0.5': 2548, '0.7': 1834}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3175
communication: {frames: 160, mean_elements: 786432.0, mean_bytes: 3145728.0, log2_volume: 19.584962500721158, mean_nonzero: 506942.55625,
  log2_l0: 18.95146275320692, mean_value_elements: 786432.0, log2_value_elements: 19.584962500721158}
