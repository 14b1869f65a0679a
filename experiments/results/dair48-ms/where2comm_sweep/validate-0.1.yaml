checkpoint: /work/runs/dair48v2/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.906707162514061, '0.5': 0.8759741216607988, '0.7': 0.5444976528306091}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.878639333593866, '0.5': 0.8483911981390436, '0.7': 0.4918917874790683}
  upper: {'0.3': 0.9402439052910861, '0.5': 0.9064923064913466, '0.7': 0.5960912871661489}
recall: {'0.3': 0.9246624022743426, '0.5': 0.8962331201137171, '0.7': 0.650319829424307}
true_positives: {'0.3': 1301, '0.5': 1261, '0.7': 915}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1591
communication: {frames: 80, mean_elements: 7054.575, mean_bytes: 29073.4, log2_volume: 12.784343455526958, mean_nonzero: 2965.175,
  log2_l0: 11.533901537555378, mean_value_elements: 6840.8, log2_value_elements: 12.739949336168504}
