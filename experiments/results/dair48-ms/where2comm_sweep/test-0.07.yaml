checkpoint: /work/runs/dair48v2/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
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
ap: {'0.3': 0.9289944482660849, '0.5': 0.9006135404169378, '0.7': 0.6127146341912348}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9117731753530741, '0.5': 0.8794193520652657, '0.7': 0.5639493570871794}
  upper: {'0.3': 0.947320537880412, '0.5': 0.9223686031771966, '0.7': 0.6717032009427016}
recall: {'0.3': 0.9396306818181818, '0.5': 0.9137073863636364, '0.7': 0.7120028409090909}
true_positives: {'0.3': 2646, '0.5': 2573, '0.7': 2005}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3187
communication: {frames: 160, mean_elements: 13950.13125, mean_bytes: 57491.45, log2_volume: 13.767991075283723, mean_nonzero: 6151.8625,
  log2_l0: 12.586807542710691, mean_value_elements: 13527.4, log2_value_elements: 13.723596955925268}
