checkpoint: /work/runs/lite12/max/checkpoints/step-00002880/model.safetensors
model: max
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/MaxFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9244400475063745, '0.5': 0.8606215592103054, '0.7': 0.48507000073446704}
recall: {'0.3': 0.9401536595228468, '0.5': 0.8855640921957137, '0.7': 0.5980590376061464}
true_positives: {'0.3': 2325, '0.5': 2190, '0.7': 1479}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2733
communication: {frames: 160, mean_elements: 67148.4, mean_bytes: 276732.8, log2_volume: 16.03506540333372, mean_nonzero: 31350.73125,
  log2_l0: 14.936211473563846, mean_value_elements: 65113.6, log2_value_elements: 15.990671283975267}
