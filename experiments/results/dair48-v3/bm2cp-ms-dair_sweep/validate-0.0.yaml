checkpoint: /work/runs/dair48v3/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: validate
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8938142158396096, '0.5': 0.8645757801368616, '0.7': 0.5597774645034457}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8615612271919213, '0.5': 0.8279035241006212, '0.7': 0.5099491375309387}
  upper: {'0.3': 0.9312719109255823, '0.5': 0.9084618262461389, '0.7': 0.6147326260572668}
recall: {'0.3': 0.9097370291400142, '0.5': 0.8827292110874201, '0.7': 0.6510305614783227}
true_positives: {'0.3': 1280, '0.5': 1242, '0.7': 916}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1531
communication: {frames: 80, mean_elements: 17309.0, mean_bytes: 71669.875, log2_volume: 14.079234757245636, mean_nonzero: 9326.3125,
  log2_l0: 13.187091056034825, mean_value_elements: 15924.8, log2_value_elements: 13.95898763329821}
