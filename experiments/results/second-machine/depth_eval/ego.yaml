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
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8912330697738505, '0.5': 0.7941216314825582, '0.7': 0.38628402938680384}
recall: {'0.3': 0.9247877072381723, '0.5': 0.8414880711686211, '0.7': 0.5054589567327133}
true_positives: {'0.3': 2287, '0.5': 2081, '0.7': 1250}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2818
communication: {frames: 160, mean_elements: 195664.7625, mean_bytes: 790727.7, log2_volume: 17.578024437126754, mean_nonzero: 103776.8875,
  log2_l0: 16.66312564643736, mean_value_elements: 193647.6, log2_value_elements: 17.56307409566078}
