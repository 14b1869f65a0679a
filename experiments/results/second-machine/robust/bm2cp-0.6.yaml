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
ap: {'0.3': 0.887151548525091, '0.5': 0.7805921927808512, '0.7': 0.37731119319637396}
recall: {'0.3': 0.9183178325919935, '0.5': 0.8285483218762636, '0.7': 0.49656287909421754}
true_positives: {'0.3': 2271, '0.5': 2049, '0.7': 1228}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2800
communication: {frames: 160, mean_elements: 201567.3, mean_bytes: 817197.075, log2_volume: 17.620902085723596, mean_nonzero: 103766.8,
  log2_l0: 16.662985404289678, mean_value_elements: 193640.4, log2_value_elements: 17.563020453904283}
pose_errors: {collaborators: 320, xy_error_before_m: 0.7545065109075774, yaw_error_before_deg: 0.48466428493119257, xy_error_after_m: 0.3187627326491128,
  yaw_error_after_deg: 0.3521174657895362}
