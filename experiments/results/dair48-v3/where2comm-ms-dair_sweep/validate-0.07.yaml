checkpoint: /work/runs/dair48v3/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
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
ap: {'0.3': 0.899633608470908, '0.5': 0.8663813643307292, '0.7': 0.5650258541625762}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8688161848656051, '0.5': 0.8284386745667058, '0.7': 0.5023584312443014}
  upper: {'0.3': 0.9388390943843374, '0.5': 0.911736937659582, '0.7': 0.618199072087319}
recall: {'0.3': 0.9168443496801706, '0.5': 0.8855721393034826, '0.7': 0.6744847192608386}
true_positives: {'0.3': 1290, '0.5': 1246, '0.7': 949}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1612
communication: {frames: 80, mean_elements: 12504.525, mean_bytes: 51533.8, log2_volume: 13.610162635536156, mean_nonzero: 5607.825,
  log2_l0: 12.4532256134023, mean_value_elements: 12125.6, log2_value_elements: 13.565768516177702}
