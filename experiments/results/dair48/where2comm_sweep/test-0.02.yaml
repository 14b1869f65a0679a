checkpoint: /work/runs/dair48/where2comm-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9294531692177921, '0.5': 0.896085897454646, '0.7': 0.48807861913673745}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.906319083790173, '0.5': 0.8683283840597881, '0.7': 0.43914726969728146}
  upper: {'0.3': 0.9512736257115476, '0.5': 0.9211721739034839, '0.7': 0.5384244896900326}
recall: {'0.3': 0.9385653409090909, '0.5': 0.9080255681818182, '0.7': 0.6171875}
true_positives: {'0.3': 2643, '0.5': 2557, '0.7': 1738}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3216
communication: {frames: 160, mean_elements: 482225.19375, mean_bytes: 1948786.35, log2_volume: 18.879347500633788, mean_nonzero: 326683.63125,
  log2_l0: 18.31753464361111, mean_value_elements: 477253.8, log2_value_elements: 18.864397159167815}
