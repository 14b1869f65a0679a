checkpoint: /work/runs/dair48v2/bm2cp_dropout-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=camera
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8657287611175475, '0.5': 0.8132245828995415, '0.7': 0.43415287187701757}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.843428416027395, '0.5': 0.7875736017324609, '0.7': 0.3924090767660532}
  upper: {'0.3': 0.8907867892248875, '0.5': 0.8410750688272113, '0.7': 0.48862194277475124}
recall: {'0.3': 0.8863636363636364, '0.5': 0.8391335227272727, '0.7': 0.5791903409090909}
true_positives: {'0.3': 2496, '0.5': 2363, '0.7': 1631}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3130
communication: {frames: 160, mean_elements: 2093.1125, mean_bytes: 8850.56875, log2_volume: 11.031434139891786, mean_nonzero: 855.475,
  log2_l0: 9.740581884462499, mean_value_elements: 1455.2, log2_value_elements: 10.507001732764124}
