checkpoint: /work/runs/lite12/cobevt/checkpoints/step-00002880/model.safetensors
model: cobevt
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/CoBEVTFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8994311749894435, '0.5': 0.7961225289267562, '0.7': 0.3208164665488159}
recall: {'0.3': 0.9280226445612616, '0.5': 0.843509906995552, '0.7': 0.4832187626364739}
true_positives: {'0.3': 2295, '0.5': 2086, '0.7': 1195}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2840
communication: {frames: 160, mean_elements: 1572864.0, mean_bytes: 6291456.0, log2_volume: 20.584962500721158, mean_nonzero: 691048.35,
  log2_l0: 19.398427128414962, mean_value_elements: 1572864.0, log2_value_elements: 20.584962500721158}
