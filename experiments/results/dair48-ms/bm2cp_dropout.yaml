checkpoint: /work/runs/dair48v2/bm2cp_dropout-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9224213564833993, '0.5': 0.8767695489442466, '0.7': 0.5401523603382214}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9037933677078965, '0.5': 0.8526566521562914, '0.7': 0.4828316743106536}
  upper: {'0.3': 0.9409027697906197, '0.5': 0.9007738212176775, '0.7': 0.6025199524837407}
recall: {'0.3': 0.9375, '0.5': 0.8948863636363636, '0.7': 0.6477272727272727}
true_positives: {'0.3': 2640, '0.5': 2520, '0.7': 1824}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3227
communication: {frames: 160, mean_elements: 19712.54375, mean_bytes: 81620.275, log2_volume: 14.266826336484728, mean_nonzero: 10718.50625,
  log2_l0: 13.387816242819532, mean_value_elements: 18140.6, log2_value_elements: 14.146934553316063}
