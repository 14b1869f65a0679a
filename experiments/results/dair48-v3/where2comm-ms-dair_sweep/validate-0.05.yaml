checkpoint: /work/runs/dair48v3/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9024207844625877, '0.5': 0.8724425844674562, '0.7': 0.5756203712041387}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8720118373789196, '0.5': 0.8348524919398245, '0.7': 0.512664939555349}
  upper: {'0.3': 0.9414723081249435, '0.5': 0.9178121704401426, '0.7': 0.6292741565609267}
recall: {'0.3': 0.9196872778962332, '0.5': 0.8912579957356077, '0.7': 0.6830135039090263}
true_positives: {'0.3': 1294, '0.5': 1254, '0.7': 961}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1606
communication: {frames: 80, mean_elements: 28391.1375, mean_bytes: 117005.9, log2_volume: 14.793153031807726, mean_nonzero: 14303.7625,
  log2_l0: 13.8041070668407, mean_value_elements: 27530.8, log2_value_elements: 14.748758912449274}
