checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion + pose-corrected (lidar boxes)
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: true
pose_boxes: lidar
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8944310103048542, '0.5': 0.7905543180468783, '0.7': 0.3839864916166917}
recall: {'0.3': 0.9268095430651031, '0.5': 0.8382531338455318, '0.7': 0.5030327537403962}
true_positives: {'0.3': 2292, '0.5': 2073, '0.7': 1244}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2809
communication: {frames: 160, mean_elements: 201550.4, mean_bytes: 817123.80625, log2_volume: 17.620781120823242, mean_nonzero: 103763.40625,
  log2_l0: 16.66293821938697, mean_value_elements: 193634.4, log2_value_elements: 17.562975750916916}
pose_errors: {collaborators: 320, xy_error_before_m: 0.0, yaw_error_before_deg: 0.0, xy_error_after_m: 0.15909917965958348,
  yaw_error_after_deg: 0.15647358031195857}
