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
ap: {'0.3': 0.9204040378136785, '0.5': 0.8938885867805615, '0.7': 0.5248923683258726}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9005718416514106, '0.5': 0.8728844519946947, '0.7': 0.4737437636553091}
  upper: {'0.3': 0.9404764339390297, '0.5': 0.9163212923740344, '0.7': 0.5774341731284165}
recall: {'0.3': 0.9296875, '0.5': 0.9055397727272727, '0.7': 0.6537642045454546}
true_positives: {'0.3': 2618, '0.5': 2550, '0.7': 1841}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3021
communication: {frames: 160, mean_elements: 271341.05, mean_bytes: 1118634.725, log2_volume: 18.049747797587134, mean_nonzero: 149460.71875,
  log2_l0: 17.189406839722814, mean_value_elements: 262144.0, log2_value_elements: 18.0}
