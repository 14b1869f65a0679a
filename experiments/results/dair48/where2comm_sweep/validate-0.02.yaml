checkpoint: /work/runs/dair48/where2comm-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: validate
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9213235751830623, '0.5': 0.8635836600177436, '0.7': 0.4812761871050533}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8946700403738872, '0.5': 0.8300347153366977, '0.7': 0.42194174520217775}
  upper: {'0.3': 0.9487320816867644, '0.5': 0.8967000349997138, '0.7': 0.5377821090381267}
recall: {'0.3': 0.9346126510305615, '0.5': 0.8820184790334044, '0.7': 0.6012793176972282}
true_positives: {'0.3': 1315, '0.5': 1241, '0.7': 846}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1574
communication: {frames: 80, mean_elements: 504746.775, mean_bytes: 2039801.4, log2_volume: 18.94520026215033, mean_nonzero: 347594.9625,
  log2_l0: 18.407047648565733, mean_value_elements: 499543.2, log2_value_elements: 18.930249920684357}
