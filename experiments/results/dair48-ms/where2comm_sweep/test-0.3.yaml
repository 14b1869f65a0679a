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
ap: {'0.3': 0.8662685224893172, '0.5': 0.8303096309478193, '0.7': 0.4978090883464701}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8455530699949947, '0.5': 0.8072567826602732, '0.7': 0.45985174955113883}
  upper: {'0.3': 0.8870219810331932, '0.5': 0.8556144602005675, '0.7': 0.5460889909554506}
recall: {'0.3': 0.8806818181818182, '0.5': 0.8483664772727273, '0.7': 0.6207386363636364}
true_positives: {'0.3': 2480, '0.5': 2389, '0.7': 1748}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3059
communication: {frames: 160, mean_elements: 24.3375, mean_bytes: 100.3, log2_volume: 4.605109073832932, mean_nonzero: 8.80625,
  log2_l0: 3.138527801422274, mean_value_elements: 23.6, log2_value_elements: 4.560714954474479}
