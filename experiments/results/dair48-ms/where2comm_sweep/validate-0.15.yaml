checkpoint: /work/runs/dair48v2/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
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
ap: {'0.3': 0.8983691337472353, '0.5': 0.859918224652538, '0.7': 0.517986338272114}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8674315705412377, '0.5': 0.831941524691992, '0.7': 0.4785840457993345}
  upper: {'0.3': 0.9335830920517058, '0.5': 0.8936198386266837, '0.7': 0.5572827674803569}
recall: {'0.3': 0.9182658137882018, '0.5': 0.8820184790334044, '0.7': 0.6261549395877755}
true_positives: {'0.3': 1292, '0.5': 1241, '0.7': 881}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1589
communication: {frames: 80, mean_elements: 3304.5375, mean_bytes: 13618.7, log2_volume: 11.690232652265605, mean_nonzero: 1325.9875,
  log2_l0: 10.372851459982112, mean_value_elements: 3204.4, log2_value_elements: 11.64583853290715}
