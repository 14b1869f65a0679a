checkpoint: /work/runs/dair48v2/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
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
ap: {'0.3': 0.8448682092889696, '0.5': 0.8020658032677745, '0.7': 0.4711642631682216}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.7992892357578956, '0.5': 0.760821598041896, '0.7': 0.4514765918096984}
  upper: {'0.3': 0.894629549586413, '0.5': 0.8483912098174812, '0.7': 0.49376059790449145}
recall: {'0.3': 0.8656716417910447, '0.5': 0.8251599147121536, '0.7': 0.5856432125088842}
true_positives: {'0.3': 1218, '0.5': 1161, '0.7': 824}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1530
communication: {frames: 80, mean_elements: 58.1625, mean_bytes: 239.7, log2_volume: 5.8620173768698844, mean_nonzero: 22.575,
  log2_l0: 4.496654082593496, mean_value_elements: 56.4, log2_value_elements: 5.817623257511431}
