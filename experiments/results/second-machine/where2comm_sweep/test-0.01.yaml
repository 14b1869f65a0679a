checkpoint: /work/runs/lite12/where2comm/checkpoints/step-00002880/model.safetensors
model: where2comm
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
ap: {'0.3': 0.9084994022840849, '0.5': 0.8210276235841106, '0.7': 0.40035847112797135}
recall: {'0.3': 0.9316619490497372, '0.5': 0.8548321876263647, '0.7': 0.5167812373635261}
true_positives: {'0.3': 2304, '0.5': 2114, '0.7': 1278}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2781
communication: {frames: 160, mean_elements: 1179165.34375, mean_bytes: 4765286.75, log2_volume: 20.16933459797534, mean_nonzero: 776188.975,
  log2_l0: 19.566048415643415, mean_value_elements: 1167009.0, log2_value_elements: 20.154384256509367}
