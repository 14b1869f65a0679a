checkpoint: /work/runs/dair12/no_fusion-dair/checkpoints/step-00002880/model.safetensors
model: no_fusion
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite
split: test
collaboration: no_fusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.871096403670608, '0.5': 0.8230133790712253, '0.7': 0.4260360478350239}
recall: {'0.3': 0.8868613138686131, '0.5': 0.8448905109489051, '0.7': 0.5726277372262774}
true_positives: {'0.3': 2430, '0.5': 2315, '0.7': 1569}
sort_order: global
num_frames: 160
num_gt: 2740
num_detections: 2977
communication: {frames: 160, mean_elements: 0.0, mean_bytes: 0.0, log2_volume: 0.0, mean_nonzero: 0.0, log2_l0: 0.0, mean_value_elements: 0.0,
  log2_value_elements: 0.0}
