checkpoint: /work/runs/dair48/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: validate
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8942194020896653, '0.5': 0.8649797537854502, '0.7': 0.5223982319094466}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8690618783430198, '0.5': 0.8411314216989736, '0.7': 0.4450820951569797}
  upper: {'0.3': 0.9233839544677425, '0.5': 0.8925776561294833, '0.7': 0.6041486654932114}
recall: {'0.3': 0.908315565031983, '0.5': 0.8834399431414357, '0.7': 0.6361051883439943}
true_positives: {'0.3': 1278, '0.5': 1243, '0.7': 895}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1547
communication: {frames: 80, mean_elements: 5770.1375, mean_bytes: 24115.775, log2_volume: 12.49438998277107, mean_nonzero: 2362.4625,
  log2_l0: 11.206075713892766, mean_value_elements: 4735.6, log2_value_elements: 12.20933151123968}
