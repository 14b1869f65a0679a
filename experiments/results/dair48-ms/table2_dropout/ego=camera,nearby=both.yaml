checkpoint: /work/runs/dair48v2/bm2cp_dropout-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=camera,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.46044559378906735, '0.5': 0.40666929149651276, '0.7': 0.20572724967810002}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.3721217749708838, '0.5': 0.32294612338707285, '0.7': 0.154084493792604}
  upper: {'0.3': 0.5379921527105435, '0.5': 0.4776780425812181, '0.7': 0.2557758780478282}
recall: {'0.3': 0.47620738636363635, '0.5': 0.4289772727272727, '0.7': 0.26029829545454547}
true_positives: {'0.3': 1341, '0.5': 1208, '0.7': 733}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 1787
communication: {frames: 160, mean_elements: 19042.55625, mean_bytes: 78634.70625, log2_volume: 14.216939536853829, mean_nonzero: 10677.48125,
  log2_l0: 13.382283744112902, mean_value_elements: 18065.4, log2_value_elements: 14.140941578500684}
