checkpoint: /work/runs/dair48v3/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9257916979409593, '0.5': 0.898189484704388, '0.7': 0.5695178254945279}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9059001039772595, '0.5': 0.8772586165457562, '0.7': 0.5179492960463282}
  upper: {'0.3': 0.9462034873127225, '0.5': 0.9194212609099578, '0.7': 0.6218269513766441}
recall: {'0.3': 0.9378551136363636, '0.5': 0.9119318181818182, '0.7': 0.6825284090909091}
true_positives: {'0.3': 2641, '0.5': 2568, '0.7': 1922}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3159
communication: {frames: 160, mean_elements: 12883.2, mean_bytes: 53094.4, log2_volume: 13.653203362033977, mean_nonzero: 5737.90625,
  log2_l0: 12.486308681181875, mean_value_elements: 12492.8, log2_value_elements: 13.608809242675523}
