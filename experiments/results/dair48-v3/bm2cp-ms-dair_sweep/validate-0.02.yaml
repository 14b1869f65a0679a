checkpoint: /work/runs/dair48v3/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.8930032217024629, '0.5': 0.8643690472635327, '0.7': 0.5583068127658386}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8610913068571768, '0.5': 0.8274227794027395, '0.7': 0.5103200548943304}
  upper: {'0.3': 0.9298729190593497, '0.5': 0.9085578851474141, '0.7': 0.6099028359067256}
recall: {'0.3': 0.9090262970859986, '0.5': 0.8827292110874201, '0.7': 0.6474769012082445}
true_positives: {'0.3': 1279, '0.5': 1242, '0.7': 911}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1538
communication: {frames: 80, mean_elements: 5080.85, mean_bytes: 21275.075, log2_volume: 12.310854157290034, mean_nonzero: 2061.675,
  log2_l0: 11.009601210557795, mean_value_elements: 4067.2, log2_value_elements: 11.989820220117597}
