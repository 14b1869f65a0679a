checkpoint: /work/runs/dair12/v2vnet-dair/checkpoints/step-00002880/model.safetensors
model: v2vnet
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite
split: test
collaboration: features/V2VNetFusion -> no_fusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8652010059135846, '0.5': 0.8221100400226422, '0.7': 0.5811908715899405}
recall: {'0.3': 0.8864963503649635, '0.5': 0.8452554744525548, '0.7': 0.6667883211678832}
true_positives: {'0.3': 2429, '0.5': 2316, '0.7': 1827}
sort_order: global
num_frames: 160
num_gt: 2740
num_detections: 3075
communication: {frames: 160, mean_elements: 0.0, mean_bytes: 0.0, log2_volume: 0.0, mean_nonzero: 0.0, log2_l0: 0.0, mean_value_elements: 0.0,
  log2_value_elements: 0.0}
