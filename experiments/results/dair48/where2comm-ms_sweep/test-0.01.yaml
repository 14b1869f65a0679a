checkpoint: /work/runs/dair48/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9341219878282969, '0.5': 0.9085075457113452, '0.7': 0.6159741563293477}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.917358079207618, '0.5': 0.8876903670148306, '0.7': 0.5681569246542328}
  upper: {'0.3': 0.9510790695448164, '0.5': 0.9292136610401756, '0.7': 0.6715186103439009}
recall: {'0.3': 0.9410511363636364, '0.5': 0.91796875, '0.7': 0.7141335227272727}
true_positives: {'0.3': 2650, '0.5': 2585, '0.7': 2011}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3063
communication: {frames: 160, mean_elements: 269855.025, mean_bytes: 1112129.8, log2_volume: 18.041825026579986, mean_nonzero: 139196.20625,
  log2_l0: 17.086760365947473, mean_value_elements: 261677.6, log2_value_elements: 17.99743090722153}
