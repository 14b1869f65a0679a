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
ap: {'0.3': 0.9238610749515637, '0.5': 0.8956103290074799, '0.7': 0.5882392087955364}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9061564633216923, '0.5': 0.8740067185746786, '0.7': 0.5432819408652176}
  upper: {'0.3': 0.9419070283801199, '0.5': 0.9171578967916704, '0.7': 0.6385592899754432}
recall: {'0.3': 0.9357244318181818, '0.5': 0.9098011363636364, '0.7': 0.6928267045454546}
true_positives: {'0.3': 2635, '0.5': 2562, '0.7': 1951}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3196
communication: {frames: 160, mean_elements: 7166.775, mean_bytes: 29535.8, log2_volume: 12.807108346659051, mean_nonzero: 2983.98125,
  log2_l0: 11.543022755035063, mean_value_elements: 6949.6, log2_value_elements: 12.762714227300599}
