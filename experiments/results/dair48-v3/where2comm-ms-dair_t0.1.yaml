checkpoint: /work/runs/dair48v3/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9183208498934421, '0.5': 0.8897510739145623, '0.7': 0.5571384280900142}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8987361422200922, '0.5': 0.8694396721093265, '0.7': 0.5085932842739556}
  upper: {'0.3': 0.9383584146588766, '0.5': 0.9111503784803877, '0.7': 0.6070384612813051}
recall: {'0.3': 0.9314630681818182, '0.5': 0.9051846590909091, '0.7': 0.6736505681818182}
true_positives: {'0.3': 2623, '0.5': 2549, '0.7': 1897}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3150
communication: {frames: 160, mean_elements: 6309.80625, mean_bytes: 26004.05, log2_volume: 12.62337999090705, mean_nonzero: 2576.70625,
  log2_l0: 11.331312360926784, mean_value_elements: 6118.6, log2_value_elements: 12.578985871548596}
