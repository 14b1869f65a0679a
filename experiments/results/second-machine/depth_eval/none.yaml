checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8886163279377692, '0.5': 0.793978382541854, '0.7': 0.38748330346874715}
recall: {'0.3': 0.9211484027496967, '0.5': 0.8390618681763041, '0.7': 0.507076425394258}
true_positives: {'0.3': 2278, '0.5': 2075, '0.7': 1254}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2803
communication: {frames: 160, mean_elements: 195692.65, mean_bytes: 790840.4, log2_volume: 17.578230045385272, mean_nonzero: 104664.76875,
  log2_l0: 16.67541637226133, mean_value_elements: 193675.2, log2_value_elements: 17.5632797039193}
