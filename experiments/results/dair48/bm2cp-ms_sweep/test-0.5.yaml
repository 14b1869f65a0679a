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
ap: {'0.3': 0.9176981573420464, '0.5': 0.8840200940009967, '0.7': 0.5277186755533088}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9008538167552976, '0.5': 0.8631372696436378, '0.7': 0.48307324852304695}
  upper: {'0.3': 0.9352492516685958, '0.5': 0.9059847848702945, '0.7': 0.5804311873583292}
recall: {'0.3': 0.9286221590909091, '0.5': 0.8991477272727273, '0.7': 0.6498579545454546}
true_positives: {'0.3': 2615, '0.5': 2532, '0.7': 1830}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3111
communication: {frames: 160, mean_elements: 4177.38125, mean_bytes: 17596.575, log2_volume: 12.028383102183469, mean_nonzero: 1471.26875,
  log2_l0: 10.52284508589668, mean_value_elements: 3076.2, log2_value_elements: 11.586933588231089}
