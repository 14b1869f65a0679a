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
ap: {'0.3': 0.8432244067272693, '0.5': 0.7585707238661901, '0.7': 0.39760615979693714}
recall: {'0.3': 0.8724075743913435, '0.5': 0.7975653742110009, '0.7': 0.5153291253381425}
true_positives: {'0.3': 1935, '0.5': 1769, '0.7': 1143}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 2406
communication: {frames: 120, mean_elements: 35542.51666666667, mean_bytes: 145113.18333333332, log2_volume: 15.117258217752667,
  mean_nonzero: 14241.416666666666, log2_l0: 13.797805045258023, mean_value_elements: 31988.8, log2_value_elements: 14.965279253012081}
