checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9275170172892607, '0.5': 0.9017280070308815, '0.7': 0.5693058061137745}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9087997702376116, '0.5': 0.8801430760736341, '0.7': 0.5116191738285488}
  upper: {'0.3': 0.9461837033429356, '0.5': 0.9228894106125589, '0.7': 0.6269711478514381}
recall: {'0.3': 0.9382102272727273, '0.5': 0.9140625, '0.7': 0.6740056818181818}
true_positives: {'0.3': 2642, '0.5': 2574, '0.7': 1898}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3117
communication: {frames: 160, mean_elements: 271341.05, mean_bytes: 1118634.725, log2_volume: 18.049747797587134, mean_nonzero: 149460.71875,
  log2_l0: 17.189406839722814, mean_value_elements: 262144.0, log2_value_elements: 18.0}
