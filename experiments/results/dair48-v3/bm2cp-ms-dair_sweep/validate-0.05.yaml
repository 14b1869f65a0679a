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
ap: {'0.3': 0.8930441762320923, '0.5': 0.864420282701369, '0.7': 0.5572376279498108}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8611732830794243, '0.5': 0.8276439357033868, '0.7': 0.5089000417362729}
  upper: {'0.3': 0.929843231718259, '0.5': 0.9085312156333363, '0.7': 0.6099009511886363}
recall: {'0.3': 0.9090262970859986, '0.5': 0.8827292110874201, '0.7': 0.6460554371002132}
true_positives: {'0.3': 1279, '0.5': 1242, '0.7': 909}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1539
communication: {frames: 80, mean_elements: 4826.75, mean_bytes: 20227.875, log2_volume: 12.236836389443244, mean_nonzero: 1923.6625,
  log2_l0: 10.909639990065722, mean_value_elements: 3820.8, log2_value_elements: 11.899659026377442}
