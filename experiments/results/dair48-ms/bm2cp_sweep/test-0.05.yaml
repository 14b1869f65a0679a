checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9252054930770106, '0.5': 0.9009031828122158, '0.7': 0.5757745732872228}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9076615174814062, '0.5': 0.8804985657354769, '0.7': 0.5209230325008439}
  upper: {'0.3': 0.9439049956052145, '0.5': 0.922678972171854, '0.7': 0.6329909673226668}
recall: {'0.3': 0.9364346590909091, '0.5': 0.9137073863636364, '0.7': 0.6775568181818182}
true_positives: {'0.3': 2637, '0.5': 2573, '0.7': 1908}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3167
communication: {frames: 160, mean_elements: 8946.0875, mean_bytes: 37249.425, log2_volume: 13.127041153802578, mean_nonzero: 4029.98125,
  log2_l0: 11.976557411108892, mean_value_elements: 7700.4, log2_value_elements: 12.910717673719994}
