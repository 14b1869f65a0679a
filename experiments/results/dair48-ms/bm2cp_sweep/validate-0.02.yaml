checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9036170336710886, '0.5': 0.8762490178116643, '0.7': 0.5804524447778967}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8751193396319202, '0.5': 0.8470806472979123, '0.7': 0.5179167868654714}
  upper: {'0.3': 0.9342741566042356, '0.5': 0.9097729639054262, '0.7': 0.6380582351915882}
recall: {'0.3': 0.9175550817341862, '0.5': 0.8933901918976546, '0.7': 0.6716417910447762}
true_positives: {'0.3': 1291, '0.5': 1257, '0.7': 945}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1599
communication: {frames: 80, mean_elements: 9646.8125, mean_bytes: 40092.375, log2_volume: 13.235836610452925, mean_nonzero: 4470.225,
  log2_l0: 12.126131733120982, mean_value_elements: 8494.8, log2_value_elements: 13.052364265926226}
