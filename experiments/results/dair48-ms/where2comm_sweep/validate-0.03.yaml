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
ap: {'0.3': 0.9173027730716569, '0.5': 0.8889716779696228, '0.7': 0.5946672146914079}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8930353831850611, '0.5': 0.8634858922205323, '0.7': 0.5348568657115771}
  upper: {'0.3': 0.9452863632999072, '0.5': 0.9157052294078194, '0.7': 0.6529997024110031}
recall: {'0.3': 0.9310589907604833, '0.5': 0.9054726368159204, '0.7': 0.689410092395167}
true_positives: {'0.3': 1310, '0.5': 1274, '0.7': 970}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1566
communication: {frames: 80, mean_elements: 135436.95, mean_bytes: 558164.4, log2_volume: 17.0472618640838, mean_nonzero: 68108.625,
  log2_l0: 16.055549886403732, mean_value_elements: 131332.8, log2_value_elements: 17.002867744725346}
