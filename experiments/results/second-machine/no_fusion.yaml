checkpoint: bm2cp/pretrained/lite-no_fusion.safetensors
model: no_fusion
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: no_fusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8082595727751789, '0.5': 0.7129266603193872, '0.7': 0.32077771709317676}
recall: {'0.3': 0.8374443995147594, '0.5': 0.7573797007682976, '0.7': 0.4435907804286292}
true_positives: {'0.3': 2071, '0.5': 1873, '0.7': 1097}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2520
communication: {frames: 160, mean_elements: 0.0, mean_bytes: 0.0, log2_volume: 0.0, mean_nonzero: 0.0, log2_l0: 0.0, mean_value_elements: 0.0,
  log2_value_elements: 0.0}
