checkpoint: /work/runs/dair48v3/bm2cp-ms-headimp-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.8592437413211318, '0.5': 0.819069580443301, '0.7': 0.5006054197463461}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8183725197780558, '0.5': 0.7743169110216931, '0.7': 0.4566227171270988}
  upper: {'0.3': 0.9050303484217908, '0.5': 0.8701805590488251, '0.7': 0.5488931135843952}
recall: {'0.3': 0.8770433546552949, '0.5': 0.8400852878464818, '0.7': 0.605543710021322}
true_positives: {'0.3': 1234, '0.5': 1182, '0.7': 852}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1531
communication: {frames: 80, mean_elements: 3171.3875, mean_bytes: 13405.775, log2_volume: 11.630898450395604, mean_nonzero: 1252.5375,
  log2_l0: 10.290638081898262, mean_value_elements: 2215.6, log2_value_elements: 11.113481728275959}
