checkpoint: /work/runs/dair48/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=camera,nearby=lidar
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.3615765870180816, '0.5': 0.3273079214214062, '0.7': 0.1103864555270768}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.2852429439352371, '0.5': 0.25580410364056083, '0.7': 0.0792798253021203}
  upper: {'0.3': 0.4291110408329116, '0.5': 0.3925710734881208, '0.7': 0.1405666032100968}
recall: {'0.3': 0.37357954545454547, '0.5': 0.34801136363636365, '0.7': 0.17791193181818182}
true_positives: {'0.3': 1052, '0.5': 980, '0.7': 501}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 1208
communication: {frames: 160, mean_elements: 3569.26875, mean_bytes: 14866.00625, log2_volume: 11.801412818633757, mean_nonzero: 1462.63125,
  log2_l0: 10.514350376180682, mean_value_elements: 3061.0, log2_value_elements: 11.579787329526992}
