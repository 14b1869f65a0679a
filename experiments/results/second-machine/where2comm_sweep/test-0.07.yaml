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
ap: {'0.3': 0.9036920510502006, '0.5': 0.8106867082435152, '0.7': 0.39625268083373044}
recall: {'0.3': 0.9320663162151234, '0.5': 0.8491710473109584, '0.7': 0.5131419328750505}
true_positives: {'0.3': 2305, '0.5': 2100, '0.7': 1269}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2908
communication: {frames: 160, mean_elements: 64391.63125, mean_bytes: 260221.85, log2_volume: 15.974585578158475, mean_nonzero: 32141.98125,
  log2_l0: 14.972171239846, mean_value_elements: 63727.8, log2_value_elements: 15.959635236692504}
