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
ap: {'0.3': 0.9262846162407024, '0.5': 0.892606686855619, '0.7': 0.4855836553500412}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9022142544746833, '0.5': 0.8660950492106283, '0.7': 0.4374829873731628}
  upper: {'0.3': 0.9495324863918176, '0.5': 0.9183506518810391, '0.7': 0.537169096260216}
recall: {'0.3': 0.9385653409090909, '0.5': 0.9073153409090909, '0.7': 0.6150568181818182}
true_positives: {'0.3': 2643, '0.5': 2555, '0.7': 1732}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3289
communication: {frames: 160, mean_elements: 17128.38125, mean_bytes: 69219.85, log2_volume: 14.06410119279577, mean_nonzero: 6684.1375,
  log2_l0: 12.70652569617725, mean_value_elements: 16951.8, log2_value_elements: 14.049150851329799}
