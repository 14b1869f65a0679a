checkpoint: /work/runs/dair48/bm2cp-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9262494139969718, '0.5': 0.8828312115817513, '0.7': 0.504600273582379}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9102865456621544, '0.5': 0.8618669136535989, '0.7': 0.4601066995966843}
  upper: {'0.3': 0.9432844211975967, '0.5': 0.9047365150149086, '0.7': 0.5532408807566119}
recall: {'0.3': 0.9375, '0.5': 0.8991477272727273, '0.7': 0.6292613636363636}
true_positives: {'0.3': 2640, '0.5': 2532, '0.7': 1772}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3222
communication: {frames: 160, mean_elements: 12474.69375, mean_bytes: 50874.275, log2_volume: 13.606716777815025, mean_nonzero: 4562.09375,
  log2_l0: 12.155480378675216, mean_value_elements: 11351.4, log2_value_elements: 13.470582619664757}
