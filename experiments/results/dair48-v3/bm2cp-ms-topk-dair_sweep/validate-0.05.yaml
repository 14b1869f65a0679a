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
ap: {'0.3': 0.9035179138288875, '0.5': 0.8694460191025863, '0.7': 0.5515502827776311}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8759902307073576, '0.5': 0.8403070871663019, '0.7': 0.5255585483039501}
  upper: {'0.3': 0.9341128200911232, '0.5': 0.901895492968715, '0.7': 0.5822409132902148}
recall: {'0.3': 0.9225302061122956, '0.5': 0.8898365316275764, '0.7': 0.6716417910447762}
true_positives: {'0.3': 1298, '0.5': 1252, '0.7': 945}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1594
communication: {frames: 80, mean_elements: 4987.625, mean_bytes: 20890.875, log2_volume: 12.284137283314422, mean_nonzero: 2457.8,
  log2_l0: 11.263151807879746, mean_value_elements: 3976.8, log2_value_elements: 11.957392293055246}
