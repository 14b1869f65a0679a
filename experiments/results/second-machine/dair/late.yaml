checkpoint: /work/runs/dair12/no_fusion-dair/checkpoints/step-00002880/model.safetensors
model: no_fusion
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite
split: test
collaboration: no_fusion -> late
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8419652055029537, '0.5': 0.798126765770261, '0.7': 0.41648908994020445}
recall: {'0.3': 0.8868613138686131, '0.5': 0.8448905109489051, '0.7': 0.5726277372262774}
true_positives: {'0.3': 2430, '0.5': 2315, '0.7': 1569}
sort_order: global
num_frames: 160
num_gt: 2740
num_detections: 3642
communication: {frames: 160, mean_elements: 39.15, mean_bytes: 156.6, log2_volume: 5.290940402403678, mean_nonzero: 39.15,
  log2_l0: 5.290940402403678, mean_value_elements: 39.15, log2_value_elements: 5.290940402403678}
