checkpoint: /work/runs/lite12/bm2cp_dropout/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=lidar
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8765674038770344, '0.5': 0.7617711700635539, '0.7': 0.35247897729229255}
recall: {'0.3': 0.9110392236150424, '0.5': 0.8119692680954307, '0.7': 0.47917509098261224}
true_positives: {'0.3': 2253, '0.5': 2008, '0.7': 1185}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2827
communication: {frames: 160, mean_elements: 15756.26875, mean_bytes: 64557.7875, log2_volume: 13.943638309445065, mean_nonzero: 6253.04375,
  log2_l0: 12.610342895895979, mean_value_elements: 13689.0, log2_value_elements: 13.74072943916681}
