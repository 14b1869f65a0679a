checkpoint: /work/runs/dair48/bm2cp-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: validate
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9098358193058729, '0.5': 0.8551673088422265, '0.7': 0.4911976905852502}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8843736687078214, '0.5': 0.823838075057426, '0.7': 0.4459250540443498}
  upper: {'0.3': 0.9399343759608582, '0.5': 0.8924104168381679, '0.7': 0.5458344907248169}
recall: {'0.3': 0.9246624022743426, '0.5': 0.8720682302771855, '0.7': 0.6083866382373845}
true_positives: {'0.3': 1301, '0.5': 1227, '0.7': 856}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1585
communication: {frames: 80, mean_elements: 11973.65, mean_bytes: 48795.075, log2_volume: 13.547575384312841, mean_nonzero: 4404.9625,
  log2_l0: 12.104914022015649, mean_value_elements: 10972.8, log2_value_elements: 13.421644094048272}
