checkpoint: /work/runs/lite12/bm2cp_dropout/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=camera,nearby=lidar
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.5111489152722369, '0.5': 0.2904811969886898, '0.7': 0.08450856348340266}
recall: {'0.3': 0.5855236554791751, '0.5': 0.3978972907399919, '0.7': 0.1500202183582693}
true_positives: {'0.3': 1448, '0.5': 984, '0.7': 371}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2402
communication: {frames: 160, mean_elements: 15756.26875, mean_bytes: 64557.7875, log2_volume: 13.943638309445065, mean_nonzero: 6253.04375,
  log2_l0: 12.610342895895979, mean_value_elements: 13689.0, log2_value_elements: 13.74072943916681}
