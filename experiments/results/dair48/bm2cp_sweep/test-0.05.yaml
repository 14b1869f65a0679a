checkpoint: /work/runs/dair48/bm2cp-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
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
ap: {'0.3': 0.925905414670734, '0.5': 0.8827208069123194, '0.7': 0.5040514712679812}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9099031411472696, '0.5': 0.8618719948632196, '0.7': 0.4589662744345163}
  upper: {'0.3': 0.9429762021500901, '0.5': 0.9048991483348525, '0.7': 0.5531845027036836}
recall: {'0.3': 0.9371448863636364, '0.5': 0.8991477272727273, '0.7': 0.62890625}
true_positives: {'0.3': 2639, '0.5': 2532, '0.7': 1771}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3225
communication: {frames: 160, mean_elements: 14123.69375, mean_bytes: 57538.275, log2_volume: 13.785829823534566, mean_nonzero: 5196.66875,
  log2_l0: 12.343371385237448, mean_value_elements: 12983.4, log2_value_elements: 13.664380615029676}
