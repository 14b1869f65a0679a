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
ap: {'0.3': 0.9033990994015031, '0.5': 0.8045812458910746, '0.7': 0.39088252908156706}
recall: {'0.3': 0.9296401132228063, '0.5': 0.8439142741609381, '0.7': 0.507076425394258}
true_positives: {'0.3': 2299, '0.5': 2087, '0.7': 1254}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2917
communication: {frames: 160, mean_elements: 19136.8875, mean_bytes: 77336.7, log2_volume: 14.224068582755711, mean_nonzero: 8594.19375,
  log2_l0: 13.069146586676585, mean_value_elements: 18939.6, log2_value_elements: 14.209118241289739}
