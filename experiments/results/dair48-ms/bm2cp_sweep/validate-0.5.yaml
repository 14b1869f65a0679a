checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9037233312061627, '0.5': 0.8742073514172087, '0.7': 0.5747882525725605}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8751537711776853, '0.5': 0.8465802093018946, '0.7': 0.5134045013012433}
  upper: {'0.3': 0.9332290728655416, '0.5': 0.9051218730377446, '0.7': 0.6342791122887498}
recall: {'0.3': 0.9175550817341862, '0.5': 0.8912579957356077, '0.7': 0.668088130774698}
true_positives: {'0.3': 1291, '0.5': 1254, '0.7': 940}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1605
communication: {frames: 80, mean_elements: 6005.2625, mean_bytes: 25084.775, log2_volume: 12.552011594568208, mean_nonzero: 2476.0375,
  log2_l0: 11.273817449236214, mean_value_elements: 4963.6, log2_value_elements: 12.277171142824127}
