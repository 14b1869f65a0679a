checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.4
noise_yaw_std_deg: 0.4
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8856034731462514, '0.5': 0.764869440238618, '0.7': 0.3696671979798156}
recall: {'0.3': 0.919530934088152, '0.5': 0.817630408410837, '0.7': 0.4892842701172665}
true_positives: {'0.3': 2274, '0.5': 2022, '0.7': 1210}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2829
communication: {frames: 160, mean_elements: 201350.56875, mean_bytes: 816318.0, log2_volume: 17.619350021871437, mean_nonzero: 103768.50625,
  log2_l0: 16.6630091265031, mean_value_elements: 193638.6, log2_value_elements: 17.56300704315351}
