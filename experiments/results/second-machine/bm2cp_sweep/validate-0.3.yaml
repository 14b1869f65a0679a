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
ap: {'0.3': 0.8423848181789687, '0.5': 0.7570657185696343, '0.7': 0.39549498305885683}
recall: {'0.3': 0.8715058611361587, '0.5': 0.7953110910730388, '0.7': 0.5126239855725879}
true_positives: {'0.3': 1933, '0.5': 1764, '0.7': 1137}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 2404
communication: {frames: 120, mean_elements: 21821.866666666665, mean_bytes: 89664.78333333334, log2_volume: 14.41348689622276,
  mean_nonzero: 7821.225, log2_l0: 12.933178872120035, mean_value_elements: 18409.6, log2_value_elements: 14.168170659996877}
