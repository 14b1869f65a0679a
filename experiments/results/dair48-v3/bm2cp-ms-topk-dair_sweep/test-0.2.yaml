checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9288684766169468, '0.5': 0.8912925183282631, '0.7': 0.5766399922061562}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9123065407965758, '0.5': 0.8659163143659654, '0.7': 0.5398060503507115}
  upper: {'0.3': 0.9460534078293, '0.5': 0.9167511221007077, '0.7': 0.6156557350090521}
recall: {'0.3': 0.9406960227272727, '0.5': 0.9058948863636364, '0.7': 0.6960227272727273}
true_positives: {'0.3': 2649, '0.5': 2551, '0.7': 1960}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3227
communication: {frames: 160, mean_elements: 5063.225, mean_bytes: 21247.325, log2_volume: 12.305840880932653, mean_nonzero: 2449.775,
  log2_l0: 11.258433535404011, mean_value_elements: 3935.2, log2_value_elements: 11.942221244835967}
