checkpoint: /work/runs/lite12/where2comm/checkpoints/step-00002880/model.safetensors
model: where2comm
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
ap: {'0.3': 0.9015934837615132, '0.5': 0.8042616060142771, '0.7': 0.3926425369219917}
recall: {'0.3': 0.9296401132228063, '0.5': 0.8443186413263243, '0.7': 0.5090982612211888}
true_positives: {'0.3': 2299, '0.5': 2088, '0.7': 1259}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2934
communication: {frames: 160, mean_elements: 39020.06875, mean_bytes: 157689.35, log2_volume: 15.251928699403019, mean_nonzero: 18526.01875,
  log2_l0: 14.177265258391563, mean_value_elements: 38617.8, log2_value_elements: 15.236978357937048}
