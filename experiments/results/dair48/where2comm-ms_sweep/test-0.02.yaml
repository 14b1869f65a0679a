checkpoint: /work/runs/dair48/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9331979910020511, '0.5': 0.9065902875040482, '0.7': 0.6173003733413494}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9160731354203717, '0.5': 0.8856825275466232, '0.7': 0.5697426725234607}
  upper: {'0.3': 0.9502312469328469, '0.5': 0.9272876030907911, '0.7': 0.674224282283651}
recall: {'0.3': 0.9399857954545454, '0.5': 0.9158380681818182, '0.7': 0.7151988636363636}
true_positives: {'0.3': 2647, '0.5': 2579, '0.7': 2014}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3053
communication: {frames: 160, mean_elements: 217515.16875, mean_bytes: 896426.15, log2_volume: 17.730756487431883, mean_nonzero: 111066.55625,
  log2_l0: 16.761064940166506, mean_value_elements: 210923.8, log2_value_elements: 17.68636236807343}
