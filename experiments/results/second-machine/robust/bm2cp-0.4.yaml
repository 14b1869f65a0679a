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
ap: {'0.3': 0.8931042910417417, '0.5': 0.7872008485139803, '0.7': 0.38450466762405733}
recall: {'0.3': 0.9243833400727861, '0.5': 0.8358269308532147, '0.7': 0.507076425394258}
true_positives: {'0.3': 2286, '0.5': 2067, '0.7': 1254}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2810
communication: {frames: 160, mean_elements: 201558.1875, mean_bytes: 817155.5125, log2_volume: 17.62083686256619, mean_nonzero: 103767.81875,
  log2_l0: 16.662999568149008, mean_value_elements: 193641.6, log2_value_elements: 17.56302939433554}
pose_errors: {collaborators: 320, xy_error_before_m: 0.5030043406050515, yaw_error_before_deg: 0.32310952328746184, xy_error_after_m: 0.2523614340370985,
  yaw_error_after_deg: 0.2490797564995598}
