checkpoint: /work/runs/dair48v3/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.8702807748718736, '0.5': 0.836075795885993, '0.7': 0.4681381514728944}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8494672073141848, '0.5': 0.8120216354768877, '0.7': 0.43113571901316555}
  upper: {'0.3': 0.8928353502309265, '0.5': 0.8612759449415545, '0.7': 0.5141973049832695}
recall: {'0.3': 0.8863636363636364, '0.5': 0.8547585227272727, '0.7': 0.6068892045454546}
true_positives: {'0.3': 2496, '0.5': 2407, '0.7': 1709}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3067
communication: {frames: 160, mean_elements: 21.65625, mean_bytes: 89.25, log2_volume: 4.436711542137214, mean_nonzero: 7.90625,
  log2_l0: 2.98299357469431, mean_value_elements: 21.0, log2_value_elements: 4.392317422778761}
