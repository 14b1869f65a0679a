checkpoint: /work/runs/dair48/no_fusion-dair/checkpoints/step-00002880/model.safetensors
model: no_fusion
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: no_fusion -> late
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9221658624979773, '0.5': 0.8735554683267782, '0.7': 0.46763091423761827}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9080798449180462, '0.5': 0.8547350280243672, '0.7': 0.43264945318984743}
  upper: {'0.3': 0.9366752162553817, '0.5': 0.8945936403890323, '0.7': 0.5088751585477299}
recall: {'0.3': 0.9460227272727273, '0.5': 0.90234375, '0.7': 0.6214488636363636}
true_positives: {'0.3': 2664, '0.5': 2541, '0.7': 1750}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3657
communication: {frames: 160, mean_elements: 110.3, mean_bytes: 441.2, log2_volume: 6.785288980704021, mean_nonzero: 110.3,
  log2_l0: 6.785288980704021, mean_value_elements: 110.3, log2_value_elements: 6.785288980704021}
