checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8902937984490715, '0.5': 0.7914433154857843, '0.7': 0.38884212726699796}
recall: {'0.3': 0.9247877072381723, '0.5': 0.8394662353416903, '0.7': 0.5062676910634857}
true_positives: {'0.3': 2287, '0.5': 2076, '0.7': 1252}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2837
communication: {frames: 160, mean_elements: 29977.40625, mean_bytes: 123763.0375, log2_volume: 14.871587941216053, mean_nonzero: 10527.13125,
  log2_l0: 13.3618247204458, mean_value_elements: 24022.2, log2_value_elements: 14.552080661473438}
