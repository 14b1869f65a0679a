checkpoint: /work/runs/dair48/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.8962029895639527, '0.5': 0.8657550740583264, '0.7': 0.5222769138406614}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8698619979708233, '0.5': 0.8407178571408859, '0.7': 0.4480791313334121}
  upper: {'0.3': 0.927083699584703, '0.5': 0.8952998690990833, '0.7': 0.6030373869390909}
recall: {'0.3': 0.9104477611940298, '0.5': 0.8841506751954513, '0.7': 0.6375266524520256}
true_positives: {'0.3': 1281, '0.5': 1244, '0.7': 897}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1550
communication: {frames: 80, mean_elements: 4577.6, mean_bytes: 19201.075, log2_volume: 12.16037568743582, mean_nonzero: 1716.3625,
  log2_l0: 10.745138570437437, mean_value_elements: 3579.2, log2_value_elements: 11.805421446171756}
