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
ap: {'0.3': 0.8745858087121194, '0.5': 0.8311957119256735, '0.7': 0.506643484906941}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.835471040380785, '0.5': 0.7982628231980688, '0.7': 0.4774363484650523}
  upper: {'0.3': 0.9201740624607978, '0.5': 0.8693466896151593, '0.7': 0.5313853233917997}
recall: {'0.3': 0.8955223880597015, '0.5': 0.8542999289267946, '0.7': 0.6112295664534471}
true_positives: {'0.3': 1260, '0.5': 1202, '0.7': 860}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1562
communication: {frames: 80, mean_elements: 1349.7, mean_bytes: 5562.4, log2_volume: 10.39842305741284, mean_nonzero: 516.6625,
  log2_l0: 9.013078364756103, mean_value_elements: 1308.8, log2_value_elements: 10.354028938054386}
