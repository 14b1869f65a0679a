checkpoint: /work/runs/lite12/table3/bm2cp/checkpoints/step-00001440/model.safetensors
model: bm2cp
checkpoint_epoch: 6
checkpoint_step: 1440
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
ap: {'0.3': 0.7785958096003771, '0.5': 0.6429515089946329, '0.7': 0.2661478726934217}
recall: {'0.3': 0.8362312980186009, '0.5': 0.7217953902143146, '0.7': 0.3894055802668823}
true_positives: {'0.3': 2068, '0.5': 1785, '0.7': 963}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2733
communication: {frames: 160, mean_elements: 200308.8, mean_bytes: 812112.5875, log2_volume: 17.611866277701665, mean_nonzero: 105180.25,
  log2_l0: 16.6825043054737, mean_value_elements: 192597.6, log2_value_elements: 17.555230199997876}
