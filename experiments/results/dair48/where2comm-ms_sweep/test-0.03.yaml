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
ap: {'0.3': 0.9315214508601741, '0.5': 0.9045463306100245, '0.7': 0.6154438946978231}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9140593296741166, '0.5': 0.8834924282109773, '0.7': 0.5665794888964312}
  upper: {'0.3': 0.9496341494885497, '0.5': 0.9255156773249117, '0.7': 0.6737041172346664}
recall: {'0.3': 0.9399857954545454, '0.5': 0.9154829545454546, '0.7': 0.7130681818181818}
true_positives: {'0.3': 2647, '0.5': 2578, '0.7': 2008}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3079
communication: {frames: 160, mean_elements: 145899.6, mean_bytes: 601283.2, log2_volume: 17.154616402388932, mean_nonzero: 73656.10625,
  log2_l0: 16.168517512297633, mean_value_elements: 141478.4, log2_value_elements: 17.110222283030478}
