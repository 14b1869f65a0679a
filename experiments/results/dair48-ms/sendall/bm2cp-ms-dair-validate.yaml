checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9054737887459163, '0.5': 0.875726872538591, '0.7': 0.5846628634666173}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.869141788329134, '0.5': 0.8372198162383114, '0.7': 0.5114426071758762}
  upper: {'0.3': 0.9379285253148343, '0.5': 0.910638305293081, '0.7': 0.6401478656022522}
recall: {'0.3': 0.9196872778962332, '0.5': 0.8933901918976546, '0.7': 0.6716417910447762}
true_positives: {'0.3': 1294, '0.5': 1257, '0.7': 945}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1541
communication: {frames: 80, mean_elements: 271222.55, mean_bytes: 1118101.475, log2_volume: 18.04911760652727, mean_nonzero: 149359.625,
  log2_l0: 17.188430684916728, mean_value_elements: 262144.0, log2_value_elements: 18.0}
