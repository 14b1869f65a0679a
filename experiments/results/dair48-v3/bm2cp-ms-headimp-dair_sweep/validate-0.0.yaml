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
ap: {'0.3': 0.8635440705145739, '0.5': 0.8243276328690196, '0.7': 0.5171532672700275}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8220949143403753, '0.5': 0.7800505103143794, '0.7': 0.4689303407257945}
  upper: {'0.3': 0.912057700549051, '0.5': 0.8755825897547678, '0.7': 0.57016291672129}
recall: {'0.3': 0.8805970149253731, '0.5': 0.8450604122245914, '0.7': 0.6204690831556503}
true_positives: {'0.3': 1239, '0.5': 1189, '0.7': 873}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1522
communication: {frames: 80, mean_elements: 15420.1625, mean_bytes: 63885.575, log2_volume: 13.912530348220612, mean_nonzero: 8258.375,
  log2_l0: 13.011642215207774, mean_value_elements: 14093.2, log2_value_elements: 13.782711606524618}
