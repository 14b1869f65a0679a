checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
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
ap: {'0.3': 0.8436205619545613, '0.5': 0.7590076111877123, '0.7': 0.3970112249646799}
recall: {'0.3': 0.872858431018936, '0.5': 0.7980162308385933, '0.7': 0.5148782687105501}
true_positives: {'0.3': 1936, '0.5': 1770, '0.7': 1142}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 2410
communication: {frames: 120, mean_elements: 31087.791666666668, mean_bytes: 127110.58333333333, log2_volume: 14.924060517466652,
  mean_nonzero: 12113.025, log2_l0: 13.564271575508268, mean_value_elements: 27580.0, log2_value_elements: 14.751334836401343}
