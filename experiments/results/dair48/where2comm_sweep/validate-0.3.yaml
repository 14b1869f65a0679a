checkpoint: /work/runs/dair48/where2comm-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: validate
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8457590933255366, '0.5': 0.7906938274414781, '0.7': 0.43541295186750933}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.7942900009469491, '0.5': 0.7452895478916257, '0.7': 0.376008469585243}
  upper: {'0.3': 0.8958693282684838, '0.5': 0.842298172211398, '0.7': 0.4962136255877499}
recall: {'0.3': 0.8692253020611229, '0.5': 0.8166311300639659, '0.7': 0.5636105188343994}
true_positives: {'0.3': 1223, '0.5': 1149, '0.7': 793}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1511
communication: {frames: 80, mean_elements: 229.1625, mean_bytes: 926.1, log2_volume: 7.840227171520838, mean_nonzero: 76.4375,
  log2_l0: 6.256208688527386, mean_value_elements: 226.8, log2_value_elements: 7.825276830054866}
