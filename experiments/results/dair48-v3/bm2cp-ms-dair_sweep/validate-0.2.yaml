checkpoint: /work/runs/dair48v3/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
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
ap: {'0.3': 0.8931294098158313, '0.5': 0.8652051704802596, '0.7': 0.558681461314274}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8612550564822973, '0.5': 0.8291843406820701, '0.7': 0.5099118382910073}
  upper: {'0.3': 0.9298544003979275, '0.5': 0.9087539152697292, '0.7': 0.6113613031564714}
recall: {'0.3': 0.9090262970859986, '0.5': 0.8834399431414357, '0.7': 0.6474769012082445}
true_positives: {'0.3': 1279, '0.5': 1243, '0.7': 911}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1535
communication: {frames: 80, mean_elements: 4465.4, mean_bytes: 18738.675, log2_volume: 12.124573699016187, mean_nonzero: 1729.05,
  log2_l0: 10.75576387354341, mean_value_elements: 3470.4, log2_value_elements: 11.760886242784911}
