checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9017366301637111, '0.5': 0.868930701853349, '0.7': 0.5395294384595847}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.874616939108381, '0.5': 0.8391882294097418, '0.7': 0.5186643750747281}
  upper: {'0.3': 0.9324844784094998, '0.5': 0.9020366440976224, '0.7': 0.5665039940388702}
recall: {'0.3': 0.9203980099502488, '0.5': 0.8891257995735607, '0.7': 0.6631130063965884}
true_positives: {'0.3': 1295, '0.5': 1251, '0.7': 933}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1593
communication: {frames: 80, mean_elements: 4284.725, mean_bytes: 17994.075, log2_volume: 12.064986897665513, mean_nonzero: 2006.7,
  log2_l0: 10.970609235760767, mean_value_elements: 3295.2, log2_value_elements: 11.686150315980894}
