checkpoint: /work/runs/dair48v3/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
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
ap: {'0.3': 0.9221192913983673, '0.5': 0.8856389956847883, '0.7': 0.5444721109222297}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9051839712942745, '0.5': 0.8683015325958438, '0.7': 0.5011660796564021}
  upper: {'0.3': 0.9408267526888101, '0.5': 0.9055708450430736, '0.7': 0.5869637171624028}
recall: {'0.3': 0.9339488636363636, '0.5': 0.90234375, '0.7': 0.6686789772727273}
true_positives: {'0.3': 2630, '0.5': 2541, '0.7': 1883}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3093
communication: {frames: 160, mean_elements: 19175.46875, mean_bytes: 79406.875, log2_volume: 14.226974224815317, mean_nonzero: 10540.54375,
  log2_l0: 13.363661672064826, mean_value_elements: 17619.8, log2_value_elements: 14.104909928061705}
