checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion + pose-corrected (lidar boxes)
noise_xy_std: 0.2
noise_yaw_std_deg: 0.2
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: true
pose_boxes: lidar
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8888489062351448, '0.5': 0.7816878868681758, '0.7': 0.3769127453093066}
recall: {'0.3': 0.9203396684189243, '0.5': 0.8301657905378084, '0.7': 0.49534977759805904}
true_positives: {'0.3': 2276, '0.5': 2053, '0.7': 1225}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2799
communication: {frames: 160, mean_elements: 201567.35625, mean_bytes: 817197.05, log2_volume: 17.62090248832652, mean_nonzero: 103767.125,
  log2_l0: 16.662989922836594, mean_value_elements: 193641.0, log2_value_elements: 17.563024924126836}
pose_errors: {collaborators: 320, xy_error_before_m: 0.2515021703025261, yaw_error_before_deg: 0.16155476164373023, xy_error_after_m: 0.28188596463982424,
  yaw_error_after_deg: 0.28072837843239085}
