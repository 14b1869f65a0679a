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
ap: {'0.3': 0.9041047140037617, '0.5': 0.8146741073095548, '0.7': 0.3970043229854744}
recall: {'0.3': 0.9324706833805095, '0.5': 0.8528103517994339, '0.7': 0.5143550343712091}
true_positives: {'0.3': 2306, '0.5': 2109, '0.7': 1272}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2890
communication: {frames: 160, mean_elements: 106162.8625, mean_bytes: 429029.3, log2_volume: 16.695919650586106, mean_nonzero: 56610.5125,
  log2_l0: 15.788782364114486, mean_value_elements: 105068.4, log2_value_elements: 16.680969309120133}
