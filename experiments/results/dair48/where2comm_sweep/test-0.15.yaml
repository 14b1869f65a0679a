checkpoint: /work/runs/dair48/where2comm-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9204400242016716, '0.5': 0.8859961161067127, '0.7': 0.48249289428010733}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8974018568244932, '0.5': 0.8602669704797464, '0.7': 0.4345494436380671}
  upper: {'0.3': 0.9427108068900384, '0.5': 0.912703267561421, '0.7': 0.5329534013702835}
recall: {'0.3': 0.9332386363636364, '0.5': 0.9012784090909091, '0.7': 0.6115056818181818}
true_positives: {'0.3': 2628, '0.5': 2538, '0.7': 1722}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3271
communication: {frames: 160, mean_elements: 7814.5625, mean_bytes: 31580.5, log2_volume: 12.931949390548779, mean_nonzero: 2840.9,
  log2_l0: 11.47213233405536, mean_value_elements: 7734.0, log2_value_elements: 12.916999049082808}
