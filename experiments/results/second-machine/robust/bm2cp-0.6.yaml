checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion + pose-corrected (lidar boxes)
noise_xy_std: 0.6
noise_yaw_std_deg: 0.6
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: true
pose_boxes: lidar
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8931087276347033, '0.5': 0.7848414751415478, '0.7': 0.38267767041375317}
recall: {'0.3': 0.9235746057420138, '0.5': 0.8329963606955115, '0.7': 0.5022240194096239}
true_positives: {'0.3': 2284, '0.5': 2060, '0.7': 1242}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2812
communication: {frames: 160, mean_elements: 201557.225, mean_bytes: 817152.29375, log2_volume: 17.62082997325393, mean_nonzero: 103767.3,
  log2_l0: 16.662992355894456, mean_value_elements: 193639.2, log2_value_elements: 17.56301151341762}
pose_errors: {collaborators: 320, xy_error_before_m: 0.7545065109075774, yaw_error_before_deg: 0.48466428493119257, xy_error_after_m: 0.29892754303050395,
  yaw_error_after_deg: 0.3148435222288726}
