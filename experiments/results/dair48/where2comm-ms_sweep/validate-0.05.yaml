checkpoint: /work/runs/dair48/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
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
ap: {'0.3': 0.9126539498222459, '0.5': 0.8832192150863272, '0.7': 0.5767192146770381}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8844603920578505, '0.5': 0.8519420375247113, '0.7': 0.5094709966779672}
  upper: {'0.3': 0.9465538603616105, '0.5': 0.916889048506472, '0.7': 0.6404924071889405}
recall: {'0.3': 0.9275053304904051, '0.5': 0.900497512437811, '0.7': 0.6794598436389481}
true_positives: {'0.3': 1305, '0.5': 1267, '0.7': 956}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1568
communication: {frames: 80, mean_elements: 29860.4625, mean_bytes: 123061.3, log2_volume: 14.865948890677931, mean_nonzero: 14100.8375,
  log2_l0: 13.783493231621366, mean_value_elements: 28955.6, log2_value_elements: 14.821554771319478}
