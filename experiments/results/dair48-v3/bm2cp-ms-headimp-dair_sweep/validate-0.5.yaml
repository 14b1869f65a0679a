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
ap: {'0.3': 0.8501175353182748, '0.5': 0.8090730261072343, '0.7': 0.4890407824012656}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8097352018798619, '0.5': 0.7654810810923804, '0.7': 0.44090753209889827}
  upper: {'0.3': 0.8930082571899862, '0.5': 0.859176237707447, '0.7': 0.5387770921040642}
recall: {'0.3': 0.8685145700071073, '0.5': 0.8308457711442786, '0.7': 0.59772565742715}
true_positives: {'0.3': 1222, '0.5': 1169, '0.7': 841}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1517
communication: {frames: 80, mean_elements: 1549.4375, mean_bytes: 6721.375, log2_volume: 10.597528846453848, mean_nonzero: 310.5125,
  log2_l0: 8.278507536561943, mean_value_elements: 642.8, log2_value_elements: 9.32822611878773}
