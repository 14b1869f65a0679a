checkpoint: /work/runs/lite12/where2comm/checkpoints/step-00002880/model.safetensors
model: where2comm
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
ap: {'0.3': 0.8393291669986027, '0.5': 0.777610340060604, '0.7': 0.4161221104262916}
recall: {'0.3': 0.8579801623083859, '0.5': 0.80297565374211, '0.7': 0.5365193868349865}
true_positives: {'0.3': 1903, '0.5': 1781, '0.7': 1190}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 2332
communication: {frames: 120, mean_elements: 288238.73333333334, mean_bytes: 1164841.0666666667, log2_volume: 18.136904691396953,
  mean_nonzero: 176573.69166666668, log2_l0: 17.429910881243064, mean_value_elements: 285267.2, log2_value_elements: 18.12195434993098}
