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
ap: {'0.3': 0.8394038327144928, '0.5': 0.7775070388293022, '0.7': 0.4167286868201572}
recall: {'0.3': 0.8570784490532011, '0.5': 0.8020739404869252, '0.7': 0.5369702434625789}
true_positives: {'0.3': 1901, '0.5': 1779, '0.7': 1191}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 2307
communication: {frames: 120, mean_elements: 616011.4333333333, mean_bytes: 2489448.2666666666, log2_volume: 19.23259760240281,
  mean_nonzero: 404716.75833333336, log2_l0: 18.626553063162035, mean_value_elements: 609660.8, log2_value_elements: 19.21764726093684}
