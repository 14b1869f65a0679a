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
ap: {'0.3': 0.8000159390833574, '0.5': 0.7210983494621477, '0.7': 0.35309046789464027}
recall: {'0.3': 0.824165915238954, '0.5': 0.7529305680793508, '0.7': 0.46798917944093776}
true_positives: {'0.3': 1828, '0.5': 1670, '0.7': 1038}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 2236
communication: {frames: 120, mean_elements: 4306.091666666666, mean_bytes: 18879.383333333335, log2_volume: 12.072163316112842,
  mean_nonzero: 410.875, log2_l0: 8.68255574108031, mean_value_elements: 1074.4, log2_value_elements: 10.06931549454008}
