checkpoint: /work/runs/dair48v3/bm2cp_lidar_only-ms-topk-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp_lidar_only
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
ap: {'0.3': 0.9159374651112464, '0.5': 0.8818357120345257, '0.7': 0.5668475664767199}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8952822230890123, '0.5': 0.85570213491012, '0.7': 0.5171279029800179}
  upper: {'0.3': 0.9375741203811067, '0.5': 0.9067246448938459, '0.7': 0.6207979291168433}
recall: {'0.3': 0.9289772727272727, '0.5': 0.8987926136363636, '0.7': 0.6811079545454546}
true_positives: {'0.3': 2616, '0.5': 2531, '0.7': 1918}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3214
communication: {frames: 160, mean_elements: 3615.975, mean_bytes: 14902.2, log2_volume: 11.820168987995746, mean_nonzero: 1836.6625,
  log2_l0: 10.842870829832016, mean_value_elements: 3506.4, log2_value_elements: 11.775774868637292}
