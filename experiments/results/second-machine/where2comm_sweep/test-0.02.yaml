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
ap: {'0.3': 0.9078020587216831, '0.5': 0.8201510189075579, '0.7': 0.3996565871221406}
recall: {'0.3': 0.931257581884351, '0.5': 0.8540234532955924, '0.7': 0.5159725030327538}
true_positives: {'0.3': 2303, '0.5': 2112, '0.7': 1276}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2805
communication: {frames: 160, mean_elements: 733428.51875, mean_bytes: 2963958.55, log2_volume: 19.4842968395582, mean_nonzero: 485681.38125,
  log2_l0: 18.889650655685926, mean_value_elements: 725867.4, log2_value_elements: 19.46934649809223}
