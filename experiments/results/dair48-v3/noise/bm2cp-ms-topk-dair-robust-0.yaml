checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion + pose-corrected (lidar boxes)
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: true
pose_boxes: lidar
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.928965277919598, '0.5': 0.8916553309967437, '0.7': 0.5675775110506822}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9111611196467764, '0.5': 0.8664368346617403, '0.7': 0.5355865878021724}
  upper: {'0.3': 0.9474207464346865, '0.5': 0.9181932631411087, '0.7': 0.6049613120786858}
recall: {'0.3': 0.9403409090909091, '0.5': 0.9058948863636364, '0.7': 0.6864346590909091}
true_positives: {'0.3': 2648, '0.5': 2551, '0.7': 1933}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3213
communication: {frames: 160, mean_elements: 19449.13125, mean_bytes: 80525.7, log2_volume: 14.24741809417951, mean_nonzero: 10839.8125,
  log2_l0: 13.404052181660084, mean_value_elements: 17814.6, log2_value_elements: 14.120772469841036}
pose_errors: {collaborators: 160, xy_error_before_m: 0.0, yaw_error_before_deg: 0.0, xy_error_after_m: 0.09981044325645129,
  yaw_error_after_deg: 0.13393430161984685}
