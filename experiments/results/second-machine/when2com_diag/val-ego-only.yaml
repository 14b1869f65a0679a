checkpoint: /work/runs/lite12/when2com/checkpoints/step-00002880/model.safetensors
model: when2com
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: validate
collaboration: features/When2comFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 1
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.7474190235604025, '0.5': 0.6186878976337993, '0.7': 0.24972269412182274}
recall: {'0.3': 0.8680367766360195, '0.5': 0.7312060573282856, '0.7': 0.38885884261763115}
true_positives: {'0.3': 1605, '0.5': 1352, '0.7': 719}
sort_order: global
num_frames: 120
num_gt: 1849
num_detections: 3225
communication: {frames: 120, mean_elements: 0.0, mean_bytes: 0.0, log2_volume: 0.0, mean_nonzero: 0.0, log2_l0: 0.0, mean_value_elements: 0.0,
  log2_value_elements: 0.0}
