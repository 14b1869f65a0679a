checkpoint: /work/runs/dair48/where2comm-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9091851514463889, '0.5': 0.8743631274442707, '0.7': 0.47222711516781146}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8870131985324156, '0.5': 0.8498474484516678, '0.7': 0.42400840657158917}
  upper: {'0.3': 0.9311032211324921, '0.5': 0.9014643671736834, '0.7': 0.521523047926224}
recall: {'0.3': 0.921875, '0.5': 0.8895596590909091, '0.7': 0.60546875}
true_positives: {'0.3': 2596, '0.5': 2505, '0.7': 1705}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3194
communication: {frames: 160, mean_elements: 3182.8125, mean_bytes: 12862.5, log2_volume: 11.636086454740612, mean_nonzero: 1107.05,
  log2_l0: 10.112504667687634, mean_value_elements: 3150.0, log2_value_elements: 11.621136113274641}
