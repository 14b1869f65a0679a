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
ap: {'0.3': 0.9006704566658422, '0.5': 0.863247412588898, '0.7': 0.5267468012565336}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8840841833654206, '0.5': 0.8404878026362782, '0.7': 0.48696915723520706}
  upper: {'0.3': 0.9175613459870036, '0.5': 0.8860052028265252, '0.7': 0.5698208873845427}
recall: {'0.3': 0.9172585227272727, '0.5': 0.8842329545454546, '0.7': 0.6395596590909091}
true_positives: {'0.3': 2583, '0.5': 2490, '0.7': 1801}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3177
communication: {frames: 160, mean_elements: 2720.43125, mean_bytes: 11592.175, log2_volume: 11.409619654123132, mean_nonzero: 905.175,
  log2_l0: 9.82205292918058, mean_value_elements: 1663.4, log2_value_elements: 10.699919421793243}
