checkpoint: /work/runs/dair48/probe-bn-bm2cp-ms/checkpoints/step-00000000/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: validate
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9083951681608458, '0.5': 0.8753908581761152, '0.7': 0.5851283912492261}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.881574162464614, '0.5': 0.8489766471845125, '0.7': 0.5229537963565116}
  upper: {'0.3': 0.9373779455082832, '0.5': 0.9035387108469445, '0.7': 0.6418782586396617}
recall: {'0.3': 0.923951670220327, '0.5': 0.8933901918976546, '0.7': 0.67590618336887}
true_positives: {'0.3': 1300, '0.5': 1257, '0.7': 951}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1658
communication: {frames: 80, mean_elements: 19776.1625, mean_bytes: 81837.575, log2_volume: 14.271474882525176, mean_nonzero: 10251.8125,
  log2_l0: 13.32359137743576, mean_value_elements: 18317.2, log2_value_elements: 14.160911366890153}
