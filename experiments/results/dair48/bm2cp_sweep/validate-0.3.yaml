checkpoint: /work/runs/dair48/bm2cp-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: validate
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9086758483827788, '0.5': 0.8545839645055027, '0.7': 0.4904296888284178}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8836552872096246, '0.5': 0.8228088743919791, '0.7': 0.4452298049718972}
  upper: {'0.3': 0.9373528981244189, '0.5': 0.8917752396473254, '0.7': 0.5455006722162788}
recall: {'0.3': 0.9232409381663113, '0.5': 0.8713574982231699, '0.7': 0.6069651741293532}
true_positives: {'0.3': 1299, '0.5': 1226, '0.7': 854}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1582
communication: {frames: 80, mean_elements: 11540.7875, mean_bytes: 47045.775, log2_volume: 13.494454050983578, mean_nonzero: 4242.275,
  log2_l0: 12.050622429405342, mean_value_elements: 10544.4, log2_value_elements: 13.364189384434317}
