checkpoint: /work/runs/dair48/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=lidar,nearby=lidar
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9168773541763338, '0.5': 0.882959907404665, '0.7': 0.5245588309190747}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8991626771409973, '0.5': 0.8626434434719553, '0.7': 0.4798716862607531}
  upper: {'0.3': 0.9343421042718705, '0.5': 0.9053120568838452, '0.7': 0.5771544162045898}
recall: {'0.3': 0.9275568181818182, '0.5': 0.8973721590909091, '0.7': 0.6455965909090909}
true_positives: {'0.3': 2612, '0.5': 2527, '0.7': 1818}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3112
communication: {frames: 160, mean_elements: 3156.65625, mean_bytes: 13009.25, log2_volume: 11.624181448885444, mean_nonzero: 1462.63125,
  log2_l0: 10.514350376180682, mean_value_elements: 3061.0, log2_value_elements: 11.579787329526992}
