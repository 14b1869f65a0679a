checkpoint: /work/runs/dair48/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.8942005191088636, '0.5': 0.8649973160745261, '0.7': 0.5210430600878574}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8683876507114748, '0.5': 0.8400180637819341, '0.7': 0.443251557681729}
  upper: {'0.3': 0.9246569805990072, '0.5': 0.8942322603273427, '0.7': 0.6024589888115686}
recall: {'0.3': 0.908315565031983, '0.5': 0.8834399431414357, '0.7': 0.6353944562899787}
true_positives: {'0.3': 1278, '0.5': 1243, '0.7': 894}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1547
communication: {frames: 80, mean_elements: 5169.5375, mean_bytes: 21640.575, log2_volume: 12.33581949821901, mean_nonzero: 2029.7125,
  log2_l0: 10.987059675028993, mean_value_elements: 4153.2, log2_value_elements: 12.020007631999242}
