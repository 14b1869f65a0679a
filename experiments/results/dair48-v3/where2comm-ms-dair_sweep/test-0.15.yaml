checkpoint: /work/runs/dair48v3/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.8977569754303505, '0.5': 0.8660340848797423, '0.7': 0.5241757888510048}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8786394262148257, '0.5': 0.844148329449786, '0.7': 0.48152536822959535}
  upper: {'0.3': 0.916799930934022, '0.5': 0.8887867248639172, '0.7': 0.571037000103956}
recall: {'0.3': 0.9119318181818182, '0.5': 0.8824573863636364, '0.7': 0.6470170454545454}
true_positives: {'0.3': 2568, '0.5': 2485, '0.7': 1822}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3111
communication: {frames: 160, mean_elements: 2534.4, mean_bytes: 10444.8, log2_volume: 11.307428525192247, mean_nonzero: 974.99375,
  log2_l0: 9.929249160562199, mean_value_elements: 2457.6, log2_value_elements: 11.263034405833794}
