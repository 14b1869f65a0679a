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
ap: {'0.3': 0.8895860583429268, '0.5': 0.8543553422103993, '0.7': 0.5160224753604417}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8677182958272898, '0.5': 0.8281177330095796, '0.7': 0.47766351483626956}
  upper: {'0.3': 0.9103489063374492, '0.5': 0.8798787232481128, '0.7': 0.5608800190877027}
recall: {'0.3': 0.9058948863636364, '0.5': 0.8753551136363636, '0.7': 0.6338778409090909}
true_positives: {'0.3': 2551, '0.5': 2465, '0.7': 1785}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3151
communication: {frames: 160, mean_elements: 1662.1625, mean_bytes: 7230.825, log2_volume: 10.698845717603046, mean_nonzero: 303.6625,
  log2_l0: 8.246324947458794, mean_value_elements: 637.2, log2_value_elements: 9.315602456637947}
