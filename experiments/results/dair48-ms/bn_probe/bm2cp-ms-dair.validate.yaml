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
ap: {'0.3': 0.8962772180816119, '0.5': 0.8658346828086102, '0.7': 0.5222651896107049}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8711673562641506, '0.5': 0.8430576272584352, '0.7': 0.4427232439500439}
  upper: {'0.3': 0.9255443034969111, '0.5': 0.8918472610230097, '0.7': 0.6014713918590269}
recall: {'0.3': 0.9104477611940298, '0.5': 0.8841506751954513, '0.7': 0.6389481165600569}
true_positives: {'0.3': 1281, '0.5': 1244, '0.7': 899}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1543
communication: {frames: 80, mean_elements: 17319.3125, mean_bytes: 71712.375, log2_volume: 14.080094042147204, mean_nonzero: 9018.0,
  log2_l0: 13.13859179463752, mean_value_elements: 15934.8, log2_value_elements: 13.959893291302874}
