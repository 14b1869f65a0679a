checkpoint: /work/runs/dair12/cobevt-dair/checkpoints/step-00002880/model.safetensors
model: cobevt
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite
split: test
collaboration: features/CoBEVTFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.892885647390983, '0.5': 0.8488615348420885, '0.7': 0.4447960537693562}
recall: {'0.3': 0.9065693430656935, '0.5': 0.8686131386861314, '0.7': 0.6010948905109489}
true_positives: {'0.3': 2484, '0.5': 2380, '0.7': 1647}
sort_order: global
num_frames: 160
num_gt: 2740
num_detections: 2988
communication: {frames: 160, mean_elements: 786432.0, mean_bytes: 3145728.0, log2_volume: 19.584962500721158, mean_nonzero: 332514.15625,
  log2_l0: 18.343056236755675, mean_value_elements: 786432.0, log2_value_elements: 19.584962500721158}
