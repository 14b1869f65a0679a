checkpoint: /work/runs/lite12/attention/checkpoints/step-00002880/model.safetensors
model: attention
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.2
noise_yaw_std_deg: 0.2
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9092509428060174, '0.5': 0.805881713820099, '0.7': 0.39458930079670024}
recall: {'0.3': 0.938536190861302, '0.5': 0.8536190861302062, '0.7': 0.5183987060250708}
true_positives: {'0.3': 2321, '0.5': 2111, '0.7': 1282}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2797
communication: {frames: 160, mean_elements: 1572864.0, mean_bytes: 6291456.0, log2_volume: 20.584962500721158, mean_nonzero: 1048078.90625,
  log2_l0: 19.99931590582763, mean_value_elements: 1572864.0, log2_value_elements: 20.584962500721158}
