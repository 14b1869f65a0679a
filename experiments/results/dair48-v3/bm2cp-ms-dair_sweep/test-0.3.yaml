checkpoint: /work/runs/dair48v3/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9207946043064668, '0.5': 0.8829406188159112, '0.7': 0.5417026878182598}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9037458542329451, '0.5': 0.866029015993176, '0.7': 0.4990050163789528}
  upper: {'0.3': 0.9395283762316147, '0.5': 0.9023495570375445, '0.7': 0.5832115628367108}
recall: {'0.3': 0.9328835227272727, '0.5': 0.8998579545454546, '0.7': 0.6644176136363636}
true_positives: {'0.3': 2627, '0.5': 2534, '0.7': 1871}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3107
communication: {frames: 160, mean_elements: 4664.75, mean_bytes: 19605.125, log2_volume: 12.187584048820595, mean_nonzero: 1766.56875,
  log2_l0: 10.786734180708669, mean_value_elements: 3548.8, log2_value_elements: 11.793115555274348}
