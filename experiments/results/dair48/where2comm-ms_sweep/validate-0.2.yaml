checkpoint: /work/runs/dair48/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.8708471096721027, '0.5': 0.8276955823735097, '0.7': 0.5010701748561998}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8284177025614488, '0.5': 0.791298436222967, '0.7': 0.47003648557796485}
  upper: {'0.3': 0.9184772177496489, '0.5': 0.8683259262428935, '0.7': 0.5307569402379186}
recall: {'0.3': 0.8912579957356077, '0.5': 0.8500355366027008, '0.7': 0.6062544420753376}
true_positives: {'0.3': 1254, '0.5': 1196, '0.7': 853}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1536
communication: {frames: 80, mean_elements: 1415.7, mean_bytes: 5834.4, log2_volume: 10.467299861970636, mean_nonzero: 540.8,
  log2_l0: 9.078951341394822, mean_value_elements: 1372.8, log2_value_elements: 10.422905742612183}
