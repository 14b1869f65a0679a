checkpoint: /work/runs/dair48/attention-ms-dair/checkpoints/step-00002880/model.safetensors
model: attention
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
ap: {'0.3': 0.9398813494588827, '0.5': 0.9113120555859068, '0.7': 0.5458580448426468}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9221189017576165, '0.5': 0.8895381638905575, '0.7': 0.5024789356629017}
  upper: {'0.3': 0.9585154256093128, '0.5': 0.9330352736880508, '0.7': 0.5967179122789453}
recall: {'0.3': 0.9470880681818182, '0.5': 0.9225852272727273, '0.7': 0.66796875}
true_positives: {'0.3': 2667, '0.5': 2598, '0.7': 1881}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3119
communication: {frames: 160, mean_elements: 262144.0, mean_bytes: 1048576.0, log2_volume: 18.0, mean_nonzero: 142507.90625,
  log2_l0: 17.120682435758077, mean_value_elements: 262144.0, log2_value_elements: 18.0}
