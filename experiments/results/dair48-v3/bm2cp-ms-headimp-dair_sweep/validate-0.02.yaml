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
ap: {'0.3': 0.8602633690182511, '0.5': 0.8207844767435855, '0.7': 0.5079804988993286}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8193613424412586, '0.5': 0.7751709069210337, '0.7': 0.46319611181863335}
  upper: {'0.3': 0.9064193558777714, '0.5': 0.8734609408304259, '0.7': 0.5576926739015241}
recall: {'0.3': 0.8777540867093105, '0.5': 0.8415067519545132, '0.7': 0.6154939587775409}
true_positives: {'0.3': 1235, '0.5': 1184, '0.7': 866}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1533
communication: {frames: 80, mean_elements: 4882.4375, mean_bytes: 20457.375, log2_volume: 12.253385860977497, mean_nonzero: 2266.5125,
  log2_l0: 11.146258402487918, mean_value_elements: 3874.8, log2_value_elements: 11.919906131447775}
