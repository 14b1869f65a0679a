checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9048430675535916, '0.5': 0.8701213759765856, '0.7': 0.5547292378604189}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8766466149346778, '0.5': 0.8406568083484766, '0.7': 0.5279475916303391}
  upper: {'0.3': 0.9363155455072886, '0.5': 0.9039566927137745, '0.7': 0.5883973815327475}
recall: {'0.3': 0.923951670220327, '0.5': 0.8905472636815921, '0.7': 0.6730632551528074}
true_positives: {'0.3': 1300, '0.5': 1253, '0.7': 947}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1590
communication: {frames: 80, mean_elements: 17483.075, mean_bytes: 72387.275, log2_volume: 14.093671334244426, mean_nonzero: 9668.425,
  log2_l0: 13.239065176457764, mean_value_elements: 16093.6, log2_value_elements: 13.974199460191953}
