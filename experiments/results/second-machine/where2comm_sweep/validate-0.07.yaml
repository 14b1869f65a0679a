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
ap: {'0.3': 0.8438640053417754, '0.5': 0.7753954467499365, '0.7': 0.41292711830590334}
recall: {'0.3': 0.8651938683498648, '0.5': 0.8038773669972948, '0.7': 0.5324616771866546}
true_positives: {'0.3': 1919, '0.5': 1783, '0.7': 1181}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 2413
communication: {frames: 120, mean_elements: 64015.958333333336, mean_bytes: 258703.66666666666, log2_volume: 15.966143974325467,
  mean_nonzero: 31909.233333333334, log2_l0: 14.961686325694554, mean_value_elements: 63356.0, log2_value_elements: 15.951193632859496}
