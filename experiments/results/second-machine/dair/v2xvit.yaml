checkpoint: /work/runs/dair12/v2xvit-dair/checkpoints/step-00002880/model.safetensors
model: v2xvit
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite
split: test
collaboration: features/V2XViTFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9113222378189454, '0.5': 0.8794214748824452, '0.7': 0.5416603517517921}
recall: {'0.3': 0.9193430656934306, '0.5': 0.8886861313868614, '0.7': 0.6445255474452555}
true_positives: {'0.3': 2519, '0.5': 2435, '0.7': 1766}
sort_order: global
num_frames: 160
num_gt: 2740
num_detections: 2925
communication: {frames: 160, mean_elements: 786432.0, mean_bytes: 3145728.0, log2_volume: 19.584962500721158, mean_nonzero: 490870.6875,
  log2_l0: 18.904983492717445, mean_value_elements: 786432.0, log2_value_elements: 19.584962500721158}
