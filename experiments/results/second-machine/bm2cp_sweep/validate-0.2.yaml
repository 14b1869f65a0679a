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
ap: {'0.3': 0.8435210803450954, '0.5': 0.7583770852510809, '0.7': 0.39684923411322814}
recall: {'0.3': 0.872858431018936, '0.5': 0.7971145175834085, '0.7': 0.5144274120829576}
true_positives: {'0.3': 1936, '0.5': 1768, '0.7': 1141}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 2408
communication: {frames: 120, mean_elements: 24329.316666666666, mean_bytes: 99797.98333333334, log2_volume: 14.570408179667314,
  mean_nonzero: 8955.058333333332, log2_l0: 13.128487114632856, mean_value_elements: 20891.2, log2_value_elements: 14.350607743391842}
