checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion + pose-corrected (lidar boxes)
noise_xy_std: 0.6
noise_yaw_std_deg: 0.6
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: true
pose_boxes: lidar
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9275769417947868, '0.5': 0.8837928388268703, '0.7': 0.551293277381201}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9083728846100199, '0.5': 0.8586122372288716, '0.7': 0.5198673323356291}
  upper: {'0.3': 0.9457579287476435, '0.5': 0.9091193065604732, '0.7': 0.5863351875944298}
recall: {'0.3': 0.9392755681818182, '0.5': 0.8998579545454546, '0.7': 0.6729403409090909}
true_positives: {'0.3': 2645, '0.5': 2534, '0.7': 1895}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3217
communication: {frames: 160, mean_elements: 19448.4625, mean_bytes: 80522.6125, log2_volume: 14.247368486879125, mean_nonzero: 10839.66875,
  log2_l0: 13.404033049522212, mean_value_elements: 17814.8, log2_value_elements: 14.120788666521765}
pose_errors: {collaborators: 160, xy_error_before_m: 0.7675173945321777, yaw_error_before_deg: 0.5234205145400519, xy_error_after_m: 0.32643194387072405,
  yaw_error_after_deg: 0.3569619512417977}
