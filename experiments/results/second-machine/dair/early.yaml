checkpoint: /work/runs/dair12/early-dair/checkpoints/step-00002880/model.safetensors
model: early
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite
split: test
collaboration: early
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9437560072810945, '0.5': 0.9025567118128313, '0.7': 0.5455131374893237}
recall: {'0.3': 0.9510948905109489, '0.5': 0.9142335766423357, '0.7': 0.660948905109489}
true_positives: {'0.3': 2606, '0.5': 2505, '0.7': 1811}
sort_order: global
num_frames: 160
num_gt: 2740
num_detections: 2973
communication: {frames: 160, mean_elements: 34885.1, mean_bytes: 139540.4, log2_volume: 15.09032334875983, mean_nonzero: 34870.05,
  log2_l0: 15.089700812339155, mean_value_elements: 34885.1, log2_value_elements: 15.09032334875983}
