checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion + pose-corrected (lidar boxes)
noise_xy_std: 0.4
noise_yaw_std_deg: 0.4
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: true
pose_boxes: lidar
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.886302273149222, '0.5': 0.7807835705815593, '0.7': 0.37743877572676765}
recall: {'0.3': 0.9175090982612212, '0.5': 0.8289526890416499, '0.7': 0.49737161342498987}
true_positives: {'0.3': 2269, '0.5': 2050, '0.7': 1230}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2796
communication: {frames: 160, mean_elements: 201571.4375, mean_bytes: 817214.58125, log2_volume: 17.62093169910567, mean_nonzero: 103768.81875,
  log2_l0: 16.66301347118857, mean_value_elements: 193642.8, log2_value_elements: 17.563038334711393}
pose_errors: {collaborators: 320, xy_error_before_m: 0.5030043406050515, yaw_error_before_deg: 0.32310952328746184, xy_error_after_m: 0.2980972808428034,
  yaw_error_after_deg: 0.31211797025067234}
