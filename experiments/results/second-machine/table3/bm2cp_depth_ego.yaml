checkpoint: /work/runs/lite12/table3/bm2cp_depth_ego/checkpoints/step-00001440/model.safetensors
model: bm2cp_depth_ego
checkpoint_epoch: 6
checkpoint_step: 1440
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.7724133404206244, '0.5': 0.639752573115688, '0.7': 0.26638804333428334}
recall: {'0.3': 0.8289526890416499, '0.5': 0.7161342498989082, '0.7': 0.3821269712899313}
true_positives: {'0.3': 2050, '0.5': 1771, '0.7': 945}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2796
communication: {frames: 160, mean_elements: 194214.00625, mean_bytes: 784864.85, log2_volume: 17.5672877226644, mean_nonzero: 106308.88125,
  log2_l0: 16.697902601880696, mean_value_elements: 192211.8, log2_value_elements: 17.552337381198427}
