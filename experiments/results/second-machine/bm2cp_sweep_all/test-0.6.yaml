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
ap: {'0.3': 0.8762739081662971, '0.5': 0.7774177960339498, '0.7': 0.3883607486435508}
recall: {'0.3': 0.9061868176304084, '0.5': 0.8224828143954711, '0.7': 0.5042458552365547}
true_positives: {'0.3': 2241, '0.5': 2034, '0.7': 1247}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2749
communication: {frames: 160, mean_elements: 15184.90625, mean_bytes: 63983.0375, log2_volume: 13.890350381036212, mean_nonzero: 3978.79375,
  log2_l0: 11.958115400189264, mean_value_elements: 9382.2, log2_value_elements: 13.195710539699006}
