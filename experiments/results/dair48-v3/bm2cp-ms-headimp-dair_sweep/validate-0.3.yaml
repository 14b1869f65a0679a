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
ap: {'0.3': 0.8497997473353484, '0.5': 0.8094180144364738, '0.7': 0.49215933719640137}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8099504223883833, '0.5': 0.7662905531182738, '0.7': 0.4464326072318553}
  upper: {'0.3': 0.8923601457006977, '0.5': 0.85832963436069, '0.7': 0.5389727779175646}
recall: {'0.3': 0.8678038379530917, '0.5': 0.8308457711442786, '0.7': 0.5998578535891969}
true_positives: {'0.3': 1221, '0.5': 1169, '0.7': 844}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1521
communication: {frames: 80, mean_elements: 1696.2875, mean_bytes: 7326.575, log2_volume: 10.72816499446452, mean_nonzero: 391.7375,
  log2_l0: 8.613743430073786, mean_value_elements: 785.2, log2_value_elements: 9.61691636257881}
