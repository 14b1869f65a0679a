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
ap: {'0.3': 0.8414297970211185, '0.5': 0.7769374130372522, '0.7': 0.41410795465867634}
recall: {'0.3': 0.8620378719567178, '0.5': 0.8038773669972948, '0.7': 0.5351668169522092}
true_positives: {'0.3': 1912, '0.5': 1783, '0.7': 1187}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 2374
communication: {frames: 120, mean_elements: 105901.36666666667, mean_bytes: 427972.5333333333, log2_volume: 16.692361681996523,
  mean_nonzero: 56432.26666666667, log2_l0: 15.784232677795274, mean_value_elements: 104809.6, log2_value_elements: 16.677411340530554}
