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
ap: {'0.3': 0.890283653849977, '0.5': 0.7826051993605523, '0.7': 0.3767207841314535}
recall: {'0.3': 0.921552769915083, '0.5': 0.8313788920339669, '0.7': 0.4957541447634452}
true_positives: {'0.3': 2279, '0.5': 2056, '0.7': 1226}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2802
communication: {frames: 160, mean_elements: 201565.3, mean_bytes: 817189.1875, log2_volume: 17.620887770879882, mean_nonzero: 103765.3375,
  log2_l0: 16.662965070653428, mean_value_elements: 193638.0, log2_value_elements: 17.563002572875554}
pose_errors: {collaborators: 320, xy_error_before_m: 0.0, yaw_error_before_deg: 0.0, xy_error_after_m: 0.27105506767647874,
  yaw_error_after_deg: 0.25706740896461694}
