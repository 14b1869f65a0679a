checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.4212629930559131, '0.5': 0.38273141516625847, '0.7': 0.15788282324997713}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.33825984262794256, '0.5': 0.30162312907239774, '0.7': 0.11925040586880865}
  upper: {'0.3': 0.49585936798314834, '0.5': 0.44851123847079766, '0.7': 0.19430712896388505}
recall: {'0.3': 0.43110795454545453, '0.5': 0.4005681818181818, '0.7': 0.2265625}
true_positives: {'0.3': 1214, '0.5': 1128, '0.7': 638}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 1470
communication: {frames: 160, mean_elements: 20250.15, mean_bytes: 83611.45625, log2_volume: 14.305644974137065, mean_nonzero: 11051.375,
  log2_l0: 13.431938258873926, mean_value_elements: 19236.4, log2_value_elements: 14.231551210460673}
