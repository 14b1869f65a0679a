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
ap: {'0.3': 0.8433843639594876, '0.5': 0.7583554667955399, '0.7': 0.39763271995115634}
recall: {'0.3': 0.8724075743913435, '0.5': 0.7971145175834085, '0.7': 0.5153291253381425}
true_positives: {'0.3': 1935, '0.5': 1768, '0.7': 1143}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 2398
communication: {frames: 120, mean_elements: 148224.18333333332, mean_bytes: 600486.5166666667, log2_volume: 17.17742132240962,
  mean_nonzero: 75153.34166666666, log2_l0: 16.197549634040318, mean_value_elements: 143508.8, log2_value_elements: 17.130779680516167}
