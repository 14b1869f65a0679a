checkpoint: /work/runs/dair48/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.8702911074288311, '0.5': 0.8330244660886864, '0.7': 0.4950034018932664}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8494399411633909, '0.5': 0.8108717288382782, '0.7': 0.45327815890285267}
  upper: {'0.3': 0.8915362398531795, '0.5': 0.8583450857783141, '0.7': 0.5458235476263351}
recall: {'0.3': 0.8852982954545454, '0.5': 0.8522727272727273, '0.7': 0.6189630681818182}
true_positives: {'0.3': 2493, '0.5': 2400, '0.7': 1743}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3036
communication: {frames: 160, mean_elements: 30.525, mean_bytes: 125.8, log2_volume: 4.931919390100041, mean_nonzero: 11.1625,
  log2_l0: 3.4805882702338606, mean_value_elements: 29.6, log2_value_elements: 4.8875252707415875}
