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
ap: {'0.3': 0.9258876517140731, '0.5': 0.88270133911416, '0.7': 0.5040427223340005}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9098674659357505, '0.5': 0.8618447432564699, '0.7': 0.4589632150838903}
  upper: {'0.3': 0.9430075383069293, '0.5': 0.9049121578560311, '0.7': 0.553177795575397}
recall: {'0.3': 0.9371448863636364, '0.5': 0.8991477272727273, '0.7': 0.62890625}
true_positives: {'0.3': 2639, '0.5': 2532, '0.7': 1771}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3226
communication: {frames: 160, mean_elements: 15091.875, mean_bytes: 61450.925, log2_volume: 13.881484435590195, mean_nonzero: 5575.53125,
  log2_l0: 12.44489355969065, mean_value_elements: 13941.6, log2_value_elements: 13.767108520354371}
