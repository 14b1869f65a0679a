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
ap: {'0.3': 0.91798830945117, '0.5': 0.8895973631637537, '0.7': 0.6019549040669554}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.894383262743894, '0.5': 0.8633407787672656, '0.7': 0.5440855789237644}
  upper: {'0.3': 0.9452776969883887, '0.5': 0.9162272155349621, '0.7': 0.656724283083739}
recall: {'0.3': 0.9310589907604833, '0.5': 0.9054726368159204, '0.7': 0.6950959488272921}
true_positives: {'0.3': 1310, '0.5': 1274, '0.7': 978}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1551
communication: {frames: 80, mean_elements: 219822.9, mean_bytes: 905936.8, log2_volume: 17.745982160976588, mean_nonzero: 111880.1625,
  log2_l0: 16.771594728803077, mean_value_elements: 213161.6, log2_value_elements: 17.701588041618134}
