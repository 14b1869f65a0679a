checkpoint: /work/runs/dair12/concat-dair/checkpoints/step-00002880/model.safetensors
model: concat
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite
split: test
collaboration: features/ConcatFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9028751936706715, '0.5': 0.8647170063133881, '0.7': 0.4569471523738027}
recall: {'0.3': 0.9149635036496351, '0.5': 0.8788321167883212, '0.7': 0.5744525547445255}
true_positives: {'0.3': 2507, '0.5': 2408, '0.7': 1574}
sort_order: global
num_frames: 160
num_gt: 2740
num_detections: 3057
communication: {frames: 160, mean_elements: 786432.0, mean_bytes: 3145728.0, log2_volume: 19.584962500721158, mean_nonzero: 337419.7375,
  log2_l0: 18.36418484154338, mean_value_elements: 786432.0, log2_value_elements: 19.584962500721158}
