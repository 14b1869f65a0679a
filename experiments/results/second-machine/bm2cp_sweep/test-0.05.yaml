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
ap: {'0.3': 0.8904958527793233, '0.5': 0.7921044715741079, '0.7': 0.3885687591493283}
recall: {'0.3': 0.9247877072381723, '0.5': 0.8402749696724626, '0.7': 0.5066720582288718}
true_positives: {'0.3': 2287, '0.5': 2078, '0.7': 1253}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2841
communication: {frames: 160, mean_elements: 37373.05, mean_bytes: 153650.5875, log2_volume: 15.189710685850919, mean_nonzero: 14107.59375,
  log2_l0: 13.784184316387478, mean_value_elements: 31341.6, log2_value_elements: 14.93579121134285}
