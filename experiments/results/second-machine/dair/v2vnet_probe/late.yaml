checkpoint: /work/runs/dair12/v2vnet-dair/checkpoints/step-00002880/model.safetensors
model: v2vnet
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite
split: test
collaboration: features/V2VNetFusion -> late
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9223485300395334, '0.5': 0.8734986825546828, '0.7': 0.5964146920900566}
recall: {'0.3': 0.9452554744525548, '0.5': 0.8996350364963503, '0.7': 0.6894160583941605}
true_positives: {'0.3': 2590, '0.5': 2465, '0.7': 1889}
sort_order: global
num_frames: 160
num_gt: 2740
num_detections: 3368
communication: {frames: 160, mean_elements: 85.85, mean_bytes: 343.4, log2_volume: 6.423746229114772, mean_nonzero: 85.85,
  log2_l0: 6.423746229114772, mean_value_elements: 85.85, log2_value_elements: 6.423746229114772}
