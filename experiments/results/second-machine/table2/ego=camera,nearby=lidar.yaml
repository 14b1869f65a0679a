checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.3187352858447592, '0.5': 0.1829171809386956, '0.7': 0.07386784184780101}
recall: {'0.3': 0.4132632430246664, '0.5': 0.2737565709664375, '0.7': 0.10230489284270117}
true_positives: {'0.3': 1022, '0.5': 677, '0.7': 253}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 1961
communication: {frames: 160, mean_elements: 14952.38125, mean_bytes: 61309.0875, log2_volume: 13.868087639491018, mean_nonzero: 5399.13125,
  log2_l0: 12.398511573022244, mean_value_elements: 12893.4, log2_value_elements: 13.6543451332672}
