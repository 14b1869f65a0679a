checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9036772119107501, '0.5': 0.8749770045825249, '0.7': 0.5779347192385583}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8750288883784975, '0.5': 0.8455316115739199, '0.7': 0.5183033940850438}
  upper: {'0.3': 0.9331822962776922, '0.5': 0.909193742979519, '0.7': 0.6341728605646435}
recall: {'0.3': 0.9175550817341862, '0.5': 0.8919687277896233, '0.7': 0.6716417910447762}
true_positives: {'0.3': 1291, '0.5': 1255, '0.7': 945}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1604
communication: {frames: 80, mean_elements: 6444.9875, mean_bytes: 26896.975, log2_volume: 12.653961845156616, mean_nonzero: 2692.9875,
  log2_l0: 11.394991817981113, mean_value_elements: 5390.0, log2_value_elements: 12.396069557639867}
