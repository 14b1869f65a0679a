checkpoint: /work/runs/lite12/attention/checkpoints/step-00002880/model.safetensors
model: attention
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion -> late
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9099235862384609, '0.5': 0.8711907498028383, '0.7': 0.4553107971860586}
recall: {'0.3': 0.9591589162959968, '0.5': 0.9211484027496967, '0.7': 0.6223210675293166}
true_positives: {'0.3': 2372, '0.5': 2278, '0.7': 1539}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 3432
communication: {frames: 160, mean_elements: 275.35, mean_bytes: 1101.4, log2_volume: 8.105122798263515, mean_nonzero: 275.35,
  log2_l0: 8.105122798263515, mean_value_elements: 275.35, log2_value_elements: 8.105122798263515}
