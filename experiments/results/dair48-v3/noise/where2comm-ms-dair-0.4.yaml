checkpoint: /work/runs/dair48v3/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.4
noise_yaw_std_deg: 0.4
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9184764730174653, '0.5': 0.8568419667282219, '0.7': 0.44870252470616967}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9020748513286647, '0.5': 0.8437536760170499, '0.7': 0.40785524469201206}
  upper: {'0.3': 0.9348836636674841, '0.5': 0.8709830510388519, '0.7': 0.49362094312065297}
recall: {'0.3': 0.9300426136363636, '0.5': 0.8803267045454546, '0.7': 0.5944602272727273}
true_positives: {'0.3': 2619, '0.5': 2479, '0.7': 1674}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3089
communication: {frames: 160, mean_elements: 270051.58125, mean_bytes: 1112939.85, log2_volume: 18.042875470254412, mean_nonzero: 160871.325,
  log2_l0: 17.295547665836423, mean_value_elements: 261868.2, log2_value_elements: 17.998481350895958}
