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
ap: {'0.3': 0.9299827548370669, '0.5': 0.8920376967474605, '0.7': 0.5744251114334111}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.913432831774313, '0.5': 0.866710013600502, '0.7': 0.5391172727003156}
  upper: {'0.3': 0.9466819442724969, '0.5': 0.9172196150280941, '0.7': 0.6132709468166866}
recall: {'0.3': 0.9421164772727273, '0.5': 0.9069602272727273, '0.7': 0.6949573863636364}
true_positives: {'0.3': 2653, '0.5': 2554, '0.7': 1957}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3235
communication: {frames: 160, mean_elements: 4869.55625, mean_bytes: 20449.175, log2_volume: 12.249574593911552, mean_nonzero: 2325.5875,
  log2_l0: 11.183379506804226, mean_value_elements: 3747.4, log2_value_elements: 11.87167426478879}
