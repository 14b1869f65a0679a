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
ap: {'0.3': 0.7814224915733679, '0.5': 0.7097034801604896, '0.7': 0.33832027540668064}
recall: {'0.3': 0.8002705139765555, '0.5': 0.7348963029756538, '0.7': 0.46798917944093776}
true_positives: {'0.3': 1775, '0.5': 1630, '0.7': 1038}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 2215
communication: {frames: 120, mean_elements: 151.96666666666667, mean_bytes: 614.1333333333333, log2_volume: 7.247611098256247,
  mean_nonzero: 60.625, log2_l0: 5.92184093707449, mean_value_elements: 150.4, log2_value_elements: 7.232660756790275}
