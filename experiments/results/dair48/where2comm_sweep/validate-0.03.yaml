checkpoint: /work/runs/dair48/where2comm-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: validate
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9192410475672428, '0.5': 0.8605473033206605, '0.7': 0.4796773165846373}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8896576497083963, '0.5': 0.8249296425857923, '0.7': 0.41965976639368785}
  upper: {'0.3': 0.9483268785810474, '0.5': 0.8951701418131194, '0.7': 0.5367004113041347}
recall: {'0.3': 0.9346126510305615, '0.5': 0.8805970149253731, '0.7': 0.6005685856432125}
true_positives: {'0.3': 1315, '0.5': 1239, '0.7': 845}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1579
communication: {frames: 80, mean_elements: 394458.9875, mean_bytes: 1594102.3, log2_volume: 18.589515783278387, mean_nonzero: 278695.925,
  log2_l0: 18.088332382421154, mean_value_elements: 390392.4, log2_value_elements: 18.574565441812418}
