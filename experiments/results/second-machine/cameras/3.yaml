checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: 3
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8942801874619772, '0.5': 0.7904667156999403, '0.7': 0.37134894925905215}
recall: {'0.3': 0.919530934088152, '0.5': 0.8305701577031945, '0.7': 0.49818034775576225}
true_positives: {'0.3': 2274, '0.5': 2054, '0.7': 1232}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2795
communication: {frames: 160, mean_elements: 155271.50625, mean_bytes: 629547.3625, log2_volume: 17.244433580637107, mean_nonzero: 81232.6875,
  log2_l0: 16.30977275480254, mean_value_elements: 149230.2, log2_value_elements: 17.18718000052143}
