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
ap: {'0.3': 0.9227322620674023, '0.5': 0.8647508399496292, '0.7': 0.4836813835884603}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8960855314211289, '0.5': 0.8309728537870225, '0.7': 0.42391587917915746}
  upper: {'0.3': 0.949524068723986, '0.5': 0.897888619293977, '0.7': 0.5402051975853135}
recall: {'0.3': 0.9346126510305615, '0.5': 0.8820184790334044, '0.7': 0.6041222459132907}
true_positives: {'0.3': 1315, '0.5': 1241, '0.7': 850}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1560
communication: {frames: 80, mean_elements: 663163.5375, mean_bytes: 2680001.1, log2_volume: 19.33900516022997, mean_nonzero: 430346.8875,
  log2_l0: 18.7151405089563, mean_value_elements: 656326.8, log2_value_elements: 19.324054818763997}
