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
ap: {'0.3': 0.9295724140946122, '0.5': 0.9018244579181429, '0.7': 0.6094929119887521}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9129241271890355, '0.5': 0.8810927257051986, '0.7': 0.5619263071480246}
  upper: {'0.3': 0.9472550625279558, '0.5': 0.9236210880878416, '0.7': 0.6674314512644837}
recall: {'0.3': 0.9396306818181818, '0.5': 0.9144176136363636, '0.7': 0.7127130681818182}
true_positives: {'0.3': 2646, '0.5': 2575, '0.7': 2007}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3165
communication: {frames: 160, mean_elements: 28752.9, mean_bytes: 118496.8, log2_volume: 14.811419852289, mean_nonzero: 13458.70625,
  log2_l0: 13.716252113686647, mean_value_elements: 27881.6, log2_value_elements: 14.767025732930545}
