checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=lidar,nearby=lidar
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8848539676362712, '0.5': 0.7768046528208727, '0.7': 0.3261351858713708}
recall: {'0.3': 0.9102304892842701, '0.5': 0.8208653457339264, '0.7': 0.4553174282248281}
true_positives: {'0.3': 2251, '0.5': 2030, '0.7': 1126}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2738
communication: {frames: 160, mean_elements: 13027.70625, mean_bytes: 52648.05, log2_volume: 13.669295474733172, mean_nonzero: 5399.13125,
  log2_l0: 12.398511573022244, mean_value_elements: 12893.4, log2_value_elements: 13.6543451332672}
