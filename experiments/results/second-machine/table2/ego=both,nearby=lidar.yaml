checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.8821437232673035, '0.5': 0.7847629797926664, '0.7': 0.385936342572911}
recall: {'0.3': 0.9134654266073595, '0.5': 0.8309745248685807, '0.7': 0.5002021835826931}
true_positives: {'0.3': 2259, '0.5': 2055, '0.7': 1237}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2767
communication: {frames: 160, mean_elements: 14952.38125, mean_bytes: 61309.0875, log2_volume: 13.868087639491018, mean_nonzero: 5399.13125,
  log2_l0: 12.398511573022244, mean_value_elements: 12893.4, log2_value_elements: 13.6543451332672}
