checkpoint: /work/runs/dair48/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9179650024771697, '0.5': 0.8865316238144461, '0.7': 0.5259731152231506}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.901024207399117, '0.5': 0.8660730248497238, '0.7': 0.4816026199941846}
  upper: {'0.3': 0.9352506695560736, '0.5': 0.9076313053389226, '0.7': 0.5774915469019254}
recall: {'0.3': 0.9289772727272727, '0.5': 0.9012784090909091, '0.7': 0.6487926136363636}
true_positives: {'0.3': 2616, '0.5': 2538, '0.7': 1827}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3116
communication: {frames: 160, mean_elements: 4912.04375, mean_bytes: 20624.275, log2_volume: 12.262107695049934, mean_nonzero: 1839.2125,
  log2_l0: 10.844872460978017, mean_value_elements: 3788.6, log2_value_elements: 11.88744911295442}
