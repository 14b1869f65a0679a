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
ap: {'0.3': 0.9328399431175378, '0.5': 0.9072754063996242, '0.7': 0.6194888501098761}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9164766091526769, '0.5': 0.8870883549751146, '0.7': 0.5714812339451446}
  upper: {'0.3': 0.9504851250852151, '0.5': 0.9283282855525727, '0.7': 0.6803716895779465}
recall: {'0.3': 0.9410511363636364, '0.5': 0.91796875, '0.7': 0.7183948863636364}
true_positives: {'0.3': 2650, '0.5': 2585, '0.7': 2023}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3117
communication: {frames: 160, mean_elements: 139027.14375, mean_bytes: 572960.35, log2_volume: 17.08500705760459, mean_nonzero: 70091.91875,
  log2_l0: 16.09696049780285, mean_value_elements: 134814.2, log2_value_elements: 17.040612938246138}
