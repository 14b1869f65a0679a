checkpoint: /work/runs/lite12/attention/checkpoints/step-00002880/model.safetensors
model: attention
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: validate
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8472725048453161, '0.5': 0.7828830244903058, '0.7': 0.4330014235935478}
recall: {'0.3': 0.8733092876465284, '0.5': 0.8142470694319206, '0.7': 0.5387736699729486}
true_positives: {'0.3': 1937, '0.5': 1806, '0.7': 1195}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 2373
communication: {frames: 120, mean_elements: 1310720.0, mean_bytes: 5242880.0, log2_volume: 20.32192809488736, mean_nonzero: 874854.7083333334,
  log2_l0: 19.738683915414168, mean_value_elements: 1310720.0, log2_value_elements: 20.32192809488736}
