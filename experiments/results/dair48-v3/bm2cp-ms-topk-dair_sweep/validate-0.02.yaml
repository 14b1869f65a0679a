checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9034761766652191, '0.5': 0.8694479393360731, '0.7': 0.5510745351331785}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8760054551718859, '0.5': 0.8404731146799024, '0.7': 0.5255746355883836}
  upper: {'0.3': 0.9340480831983414, '0.5': 0.9016944778591863, '0.7': 0.5809035325075064}
recall: {'0.3': 0.9225302061122956, '0.5': 0.8898365316275764, '0.7': 0.6709310589907604}
true_positives: {'0.3': 1298, '0.5': 1252, '0.7': 944}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1593
communication: {frames: 80, mean_elements: 5234.7125, mean_bytes: 21909.175, log2_volume: 12.353894588539442, mean_nonzero: 2610.5,
  log2_l0: 11.350110443347928, mean_value_elements: 4216.4, log2_value_elements: 12.041796023231727}
