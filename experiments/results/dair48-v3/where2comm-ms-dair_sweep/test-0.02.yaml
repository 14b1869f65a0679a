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
ap: {'0.3': 0.9323151285004208, '0.5': 0.9091485425298499, '0.7': 0.596987786736993}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9140777796250593, '0.5': 0.8911132321795758, '0.7': 0.5512374660077773}
  upper: {'0.3': 0.9508133754807135, '0.5': 0.927669561660824, '0.7': 0.6488746095312344}
recall: {'0.3': 0.9406960227272727, '0.5': 0.9190340909090909, '0.7': 0.6999289772727273}
true_positives: {'0.3': 2649, '0.5': 2588, '0.7': 1971}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3086
communication: {frames: 160, mean_elements: 228014.325, mean_bytes: 939695.4, log2_volume: 17.79876493899024, mean_nonzero: 134512.1875,
  log2_l0: 17.037377368774386, mean_value_elements: 221104.8, log2_value_elements: 17.754370819631784}
