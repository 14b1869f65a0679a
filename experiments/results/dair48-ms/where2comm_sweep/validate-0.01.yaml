checkpoint: /work/runs/dair48v2/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9190001533502186, '0.5': 0.8899435852968038, '0.7': 0.6003570269989462}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8952467925917612, '0.5': 0.8626490276331666, '0.7': 0.5423342126580002}
  upper: {'0.3': 0.9457818951737736, '0.5': 0.9167652130732776, '0.7': 0.6541978120739784}
recall: {'0.3': 0.9317697228144989, '0.5': 0.9054726368159204, '0.7': 0.6936744847192609}
true_positives: {'0.3': 1311, '0.5': 1274, '0.7': 976}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1554
communication: {frames: 80, mean_elements: 269949.075, mean_bytes: 1112517.4, log2_volume: 18.042327747733708, mean_nonzero: 138886.0375,
  log2_l0: 17.083542043935996, mean_value_elements: 261768.8, log2_value_elements: 17.997933628375254}
