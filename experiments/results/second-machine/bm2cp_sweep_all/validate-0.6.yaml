checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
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
ap: {'0.3': 0.8281838494296585, '0.5': 0.7442700118397325, '0.7': 0.3734266855800436}
recall: {'0.3': 0.8552750225428314, '0.5': 0.7790802524797115, '0.7': 0.49413886384129846}
true_positives: {'0.3': 1897, '0.5': 1728, '0.7': 1096}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 2352
communication: {frames: 120, mean_elements: 11338.591666666667, mean_bytes: 47299.38333333333, log2_volume: 13.468953838022502,
  mean_nonzero: 3361.7083333333335, log2_l0: 11.714978844361966, mean_value_elements: 8034.4, log2_value_elements: 12.971974573734157}
