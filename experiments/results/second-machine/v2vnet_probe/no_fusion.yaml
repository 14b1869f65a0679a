checkpoint: /work/runs/lite12/v2vnet/checkpoints/step-00002880/model.safetensors
model: v2vnet
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/V2VNetFusion -> no_fusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.809850652158127, '0.5': 0.7392152620880599, '0.7': 0.46443307838871234}
recall: {'0.3': 0.850788515972503, '0.5': 0.7852810351799434, '0.7': 0.5547917509098261}
true_positives: {'0.3': 2104, '0.5': 1942, '0.7': 1372}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2926
communication: {frames: 160, mean_elements: 0.0, mean_bytes: 0.0, log2_volume: 0.0, mean_nonzero: 0.0, log2_l0: 0.0, mean_value_elements: 0.0,
  log2_value_elements: 0.0}
