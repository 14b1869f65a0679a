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
ap: {'0.3': 0.9167466370380506, '0.5': 0.8860283409349068, '0.7': 0.5261827135053089}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8996207492806477, '0.5': 0.8655423229623218, '0.7': 0.48135805435156737}
  upper: {'0.3': 0.9340966404353838, '0.5': 0.9071588034549403, '0.7': 0.5769998121722056}
recall: {'0.3': 0.9275568181818182, '0.5': 0.9002130681818182, '0.7': 0.6502130681818182}
true_positives: {'0.3': 2612, '0.5': 2535, '0.7': 1831}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3100
communication: {frames: 160, mean_elements: 5770.25, mean_bytes: 24161.125, log2_volume: 12.49441811062936, mean_nonzero: 2287.8125,
  log2_l0: 11.159753104084057, mean_value_elements: 4620.8, log2_value_elements: 12.173926931999809}
