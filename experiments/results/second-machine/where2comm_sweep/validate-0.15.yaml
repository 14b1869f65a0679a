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
ap: {'0.3': 0.8405741868070027, '0.5': 0.7677523029454131, '0.7': 0.3981101682333742}
recall: {'0.3': 0.8624887285843101, '0.5': 0.7980162308385933, '0.7': 0.5189359783588818}
true_positives: {'0.3': 1913, '0.5': 1770, '0.7': 1151}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 2427
communication: {frames: 120, mean_elements: 17328.241666666665, mean_bytes: 70027.53333333334, log2_volume: 14.080837648157168,
  mean_nonzero: 7677.583333333333, log2_l0: 12.906436551118759, mean_value_elements: 17149.6, log2_value_elements: 14.065887306691197}
