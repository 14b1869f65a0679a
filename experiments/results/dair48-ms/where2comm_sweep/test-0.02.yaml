checkpoint: /work/runs/dair48v2/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9341692647924927, '0.5': 0.9096933280798273, '0.7': 0.6174158900758304}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9169973650351674, '0.5': 0.8891665223592902, '0.7': 0.5685634678305507}
  upper: {'0.3': 0.9519921629135497, '0.5': 0.9303012266286372, '0.7': 0.6773665113741372}
recall: {'0.3': 0.9410511363636364, '0.5': 0.9190340909090909, '0.7': 0.7173295454545454}
true_positives: {'0.3': 2650, '0.5': 2588, '0.7': 2020}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3090
communication: {frames: 160, mean_elements: 216683.15625, mean_bytes: 892997.25, log2_volume: 17.725227485094702, mean_nonzero: 110618.91875,
  log2_l0: 16.75523861997938, mean_value_elements: 210117.0, log2_value_elements: 17.68083336573625}
