checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=lidar,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9256483908983381, '0.5': 0.8999419253425571, '0.7': 0.5686953550378566}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9084081906893422, '0.5': 0.8792325749727651, '0.7': 0.5154240701167836}
  upper: {'0.3': 0.9442208346272051, '0.5': 0.9218452068188788, '0.7': 0.6232355438184648}
recall: {'0.3': 0.9371448863636364, '0.5': 0.9129971590909091, '0.7': 0.6747159090909091}
true_positives: {'0.3': 2639, '0.5': 2571, '0.7': 1900}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3172
communication: {frames: 160, mean_elements: 20634.9875, mean_bytes: 85265.56875, log2_volume: 14.332804943957228, mean_nonzero: 11182.6125,
  log2_l0: 13.44896965185357, mean_value_elements: 19435.2, log2_value_elements: 14.246384333510251}
