checkpoint: /work/runs/dair48/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9165016382953085, '0.5': 0.8885311271119544, '0.7': 0.5921686504662645}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8904974678027495, '0.5': 0.8600557716521811, '0.7': 0.5336122672557685}
  upper: {'0.3': 0.9457399339846168, '0.5': 0.9159496660418316, '0.7': 0.6505310706726907}
recall: {'0.3': 0.9289267945984364, '0.5': 0.9033404406538735, '0.7': 0.6879886282871357}
true_positives: {'0.3': 1307, '0.5': 1271, '0.7': 968}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1533
communication: {frames: 80, mean_elements: 269821.6125, mean_bytes: 1111992.1, log2_volume: 18.04164638609505, mean_nonzero: 138815.0625,
  log2_l0: 17.08280459433456, mean_value_elements: 261645.2, log2_value_elements: 17.997252266736595}
