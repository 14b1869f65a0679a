checkpoint: /work/runs/dair48/probe-bn-where2comm-ms/checkpoints/step-00000000/model.safetensors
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
ap: {'0.3': 0.9206414752339805, '0.5': 0.89095071097979, '0.7': 0.5983135249605596}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8971356274533085, '0.5': 0.864703657960918, '0.7': 0.5360161711356795}
  upper: {'0.3': 0.9478701190737222, '0.5': 0.91791812939955, '0.7': 0.6536620918524052}
recall: {'0.3': 0.9339019189765458, '0.5': 0.9068941009239516, '0.7': 0.6929637526652452}
true_positives: {'0.3': 1314, '0.5': 1276, '0.7': 975}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1568
communication: {frames: 80, mean_elements: 269983.725, mean_bytes: 1112660.2, log2_volume: 18.042512916640785, mean_nonzero: 138789.8625,
  log2_l0: 17.082542668757192, mean_value_elements: 261802.4, log2_value_elements: 17.99811879728233}
