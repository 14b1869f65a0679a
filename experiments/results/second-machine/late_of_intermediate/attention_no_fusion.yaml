checkpoint: /work/runs/lite12/attention/checkpoints/step-00002880/model.safetensors
model: attention
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion -> no_fusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8148023332599283, '0.5': 0.7169401283510171, '0.7': 0.33542093427941827}
recall: {'0.3': 0.850788515972503, '0.5': 0.7670845127375657, '0.7': 0.4553174282248281}
true_positives: {'0.3': 2104, '0.5': 1897, '0.7': 1126}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2766
communication: {frames: 160, mean_elements: 0.0, mean_bytes: 0.0, log2_volume: 0.0, mean_nonzero: 0.0, log2_l0: 0.0, mean_value_elements: 0.0,
  log2_value_elements: 0.0}
