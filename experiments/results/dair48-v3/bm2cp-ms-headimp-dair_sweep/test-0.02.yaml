checkpoint: /work/runs/dair48v3/bm2cp-ms-headimp-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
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
ap: {'0.3': 0.902405050783001, '0.5': 0.8656151562595157, '0.7': 0.5388573441079334}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8862320394810588, '0.5': 0.8428332824750275, '0.7': 0.49600687549836564}
  upper: {'0.3': 0.9186966459753336, '0.5': 0.887264950800025, '0.7': 0.5820113877694107}
recall: {'0.3': 0.9186789772727273, '0.5': 0.8860085227272727, '0.7': 0.6448863636363636}
true_positives: {'0.3': 2587, '0.5': 2495, '0.7': 1816}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3188
communication: {frames: 160, mean_elements: 5930.09375, mean_bytes: 24819.875, log2_volume: 12.533839197458823, mean_nonzero: 2832.5625,
  log2_l0: 11.467892073874788, mean_value_elements: 4775.8, log2_value_elements: 12.221526705634616}
