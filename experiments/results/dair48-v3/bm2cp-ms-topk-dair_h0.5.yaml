checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9295019409233168, '0.5': 0.891095121020854, '0.7': 0.5711573402975836}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.913225924280347, '0.5': 0.8658733147580417, '0.7': 0.5370982912184898}
  upper: {'0.3': 0.9462411584286261, '0.5': 0.9158516513099945, '0.7': 0.6094958237481418}
recall: {'0.3': 0.9417613636363636, '0.5': 0.9058948863636364, '0.7': 0.69140625}
true_positives: {'0.3': 2652, '0.5': 2551, '0.7': 1947}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3237
communication: {frames: 160, mean_elements: 4585.34375, mean_bytes: 19277.875, log2_volume: 12.16281417722413, mean_nonzero: 2142.91875,
  log2_l0: 11.065361435099199, mean_value_elements: 3471.8, log2_value_elements: 11.761468125497776}
