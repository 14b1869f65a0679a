checkpoint: /work/runs/dair48v3/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.2
noise_yaw_std_deg: 0.2
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9295680192858016, '0.5': 0.8994937796548089, '0.7': 0.5404754072639301}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9108995187984129, '0.5': 0.8827552289644738, '0.7': 0.4989282409551883}
  upper: {'0.3': 0.9482160180930592, '0.5': 0.9162684771175454, '0.7': 0.5871776582429955}
recall: {'0.3': 0.9382102272727273, '0.5': 0.9108664772727273, '0.7': 0.66015625}
true_positives: {'0.3': 2642, '0.5': 2565, '0.7': 1859}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3088
communication: {frames: 160, mean_elements: 270051.58125, mean_bytes: 1112939.85, log2_volume: 18.042875470254412, mean_nonzero: 160871.325,
  log2_l0: 17.295547665836423, mean_value_elements: 261868.2, log2_value_elements: 17.998481350895958}
