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
ap: {'0.3': 0.9314764860050402, '0.5': 0.8945725032366232, '0.7': 0.5776228392901708}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9135764125916622, '0.5': 0.868734528654048, '0.7': 0.5402159474723814}
  upper: {'0.3': 0.9493286955158431, '0.5': 0.9205447463746893, '0.7': 0.6164755214153534}
recall: {'0.3': 0.9431818181818182, '0.5': 0.9090909090909091, '0.7': 0.6967329545454546}
true_positives: {'0.3': 2656, '0.5': 2560, '0.7': 1962}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3225
communication: {frames: 160, mean_elements: 19376.15, mean_bytes: 80233.925, log2_volume: 14.24199431832658, mean_nonzero: 10840.0875,
  log2_l0: 13.40408878156472, mean_value_elements: 17814.4, log2_value_elements: 14.120756272978472}
