checkpoint: /work/runs/lite12/where2comm/checkpoints/step-00002880/model.safetensors
model: where2comm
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
ap: {'0.3': 0.9196424364889557, '0.5': 0.8733152069855248, '0.7': 0.42305427285489344}
recall: {'0.3': 0.9607763849575415, '0.5': 0.9134654266073595, '0.7': 0.5984634047715326}
true_positives: {'0.3': 2376, '0.5': 2259, '0.7': 1480}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 3226
communication: {frames: 160, mean_elements: 266.15, mean_bytes: 1064.6, log2_volume: 8.056095756038124, mean_nonzero: 266.15,
  log2_l0: 8.056095756038124, mean_value_elements: 266.15, log2_value_elements: 8.056095756038124}
