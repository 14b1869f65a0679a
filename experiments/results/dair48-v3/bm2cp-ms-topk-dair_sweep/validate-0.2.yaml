checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9023876252446953, '0.5': 0.867630056422768, '0.7': 0.5471250505889711}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8752238934472627, '0.5': 0.8373306000378015, '0.7': 0.5227530861425346}
  upper: {'0.3': 0.933075997564666, '0.5': 0.9005674320636027, '0.7': 0.5774225309853392}
recall: {'0.3': 0.9211087420042644, '0.5': 0.8877043354655295, '0.7': 0.6687988628287136}
true_positives: {'0.3': 1296, '0.5': 1249, '0.7': 941}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1592
communication: {frames: 80, mean_elements: 4628.3375, mean_bytes: 19410.175, log2_volume: 12.176278354773665, mean_nonzero: 2228.9625,
  log2_l0: 11.122156629604692, mean_value_elements: 3628.4, log2_value_elements: 11.825117794058356}
