checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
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
ap: {'0.3': 0.9261268813386109, '0.5': 0.9013640833883608, '0.7': 0.5760734712934871}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9084099930630348, '0.5': 0.8811717126319024, '0.7': 0.5215782203104501}
  upper: {'0.3': 0.944606405129853, '0.5': 0.9229535446047673, '0.7': 0.6334114411046724}
recall: {'0.3': 0.9375, '0.5': 0.9144176136363636, '0.7': 0.6772017045454546}
true_positives: {'0.3': 2640, '0.5': 2575, '0.7': 1907}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3174
communication: {frames: 160, mean_elements: 7195.85, mean_bytes: 30036.325, log2_volume: 12.81294939808422, mean_nonzero: 3056.15625,
  log2_l0: 11.577502589599089, mean_value_elements: 6003.2, log2_value_elements: 12.551516017628014}
