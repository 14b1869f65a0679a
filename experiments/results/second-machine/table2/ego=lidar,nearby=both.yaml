checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=lidar,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8968511471041898, '0.5': 0.7916942932632973, '0.7': 0.33013035505853927}
recall: {'0.3': 0.9231702385766276, '0.5': 0.8350181965224424, '0.7': 0.4625960372017792}
true_positives: {'0.3': 2283, '0.5': 2065, '0.7': 1144}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2786
communication: {frames: 160, mean_elements: 199435.3625, mean_bytes: 807699.85, log2_volume: 17.605561715567596, mean_nonzero: 103761.625,
  log2_l0: 16.66291345321273, mean_value_elements: 193638.0, log2_value_elements: 17.563002572875554}
