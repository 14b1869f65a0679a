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
ap: {'0.3': 0.8413454281919164, '0.5': 0.7596578294829723, '0.7': 0.3909366819304318}
recall: {'0.3': 0.8692515779981965, '0.5': 0.7962128043282236, '0.7': 0.5081154192966637}
true_positives: {'0.3': 1928, '0.5': 1766, '0.7': 1127}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 2385
communication: {frames: 120, mean_elements: 16755.233333333334, mean_bytes: 69189.31666666667, log2_volume: 14.0323241571989,
  mean_nonzero: 5690.958333333333, log2_l0: 12.474455901399645, mean_value_elements: 13395.2, log2_value_elements: 13.709428501368347}
