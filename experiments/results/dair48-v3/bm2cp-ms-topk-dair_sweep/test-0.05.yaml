checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9287309581214851, '0.5': 0.8922406026482763, '0.7': 0.5797807072399861}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9121618363474421, '0.5': 0.8674587775415898, '0.7': 0.5441150382788849}
  upper: {'0.3': 0.9461476165731763, '0.5': 0.9172738897319138, '0.7': 0.6187306490379084}
recall: {'0.3': 0.9403409090909091, '0.5': 0.9066051136363636, '0.7': 0.6985085227272727}
true_positives: {'0.3': 2648, '0.5': 2553, '0.7': 1967}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3226
communication: {frames: 160, mean_elements: 5578.23125, mean_bytes: 23369.775, log2_volume: 12.445592028335017, mean_nonzero: 2777.94375,
  log2_l0: 11.43980167144804, mean_value_elements: 4434.6, log2_value_elements: 12.11458826426357}
