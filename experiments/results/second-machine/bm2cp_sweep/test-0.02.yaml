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
ap: {'0.3': 0.8907079064752695, '0.5': 0.7919498285149018, '0.7': 0.3883306028617607}
recall: {'0.3': 0.9247877072381723, '0.5': 0.8398706025070765, '0.7': 0.5062676910634857}
true_positives: {'0.3': 2287, '0.5': 2077, '0.7': 1252}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2832
communication: {frames: 160, mean_elements: 42164.24375, mean_bytes: 173012.9375, log2_volume: 15.36373245831214, mean_nonzero: 16463.11875,
  log2_l0: 14.006950043313324, mean_value_elements: 36083.4, log2_value_elements: 15.139047664152567}
