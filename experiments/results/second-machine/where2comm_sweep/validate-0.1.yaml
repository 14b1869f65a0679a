checkpoint: /work/runs/lite12/where2comm/checkpoints/step-00002880/model.safetensors
model: where2comm
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: validate
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8450726121544733, '0.5': 0.7725395459332602, '0.7': 0.4111509428193489}
recall: {'0.3': 0.866546438232642, '0.5': 0.8020739404869252, '0.7': 0.5297565374211001}
true_positives: {'0.3': 1922, '0.5': 1779, '0.7': 1175}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 2434
communication: {frames: 120, mean_elements: 37833.23333333333, mean_bytes: 152893.06666666668, log2_volume: 15.207366457935949,
  mean_nonzero: 17834.858333333334, log2_l0: 14.122412135718111, mean_value_elements: 37443.2, log2_value_elements: 15.192416116469978}
