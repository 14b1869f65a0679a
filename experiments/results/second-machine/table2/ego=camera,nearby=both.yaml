checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=camera,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.3375927015330617, '0.5': 0.19086720840489196, '0.7': 0.07394907273296364}
recall: {'0.3': 0.44520824909017387, '0.5': 0.2964011322280631, '0.7': 0.10958350181965225}
true_positives: {'0.3': 1101, '0.5': 733, '0.7': 271}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2132
communication: {frames: 160, mean_elements: 199374.45, mean_bytes: 807422.40625, log2_volume: 17.60512101346044, mean_nonzero: 103761.31875,
  log2_l0: 16.662909195125906, mean_value_elements: 193645.2, log2_value_elements: 17.563056215296893}
