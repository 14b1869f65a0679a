checkpoint: /work/runs/dair48v3/bm2cp-ms-headimp-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.8945257577454763, '0.5': 0.8594541409569807, '0.7': 0.5202389977550265}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8743193843950549, '0.5': 0.835501627578467, '0.7': 0.4820318961541516}
  upper: {'0.3': 0.9138759325450692, '0.5': 0.8831147088907886, '0.7': 0.5655882800078934}
recall: {'0.3': 0.9108664772727273, '0.5': 0.8803267045454546, '0.7': 0.6363636363636364}
true_positives: {'0.3': 2565, '0.5': 2479, '0.7': 1792}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3166
communication: {frames: 160, mean_elements: 2090.3375, mean_bytes: 8995.425, log2_volume: 11.029520179248944, mean_nonzero: 541.7625,
  log2_l0: 9.081516725550923, mean_value_elements: 1052.4, log2_value_elements: 10.039467438278527}
