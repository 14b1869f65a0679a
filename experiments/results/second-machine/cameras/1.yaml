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
max_cameras: 1
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8852418731524416, '0.5': 0.7771555918732516, '0.7': 0.32427449692464355}
recall: {'0.3': 0.9102304892842701, '0.5': 0.8204609785685403, '0.7': 0.45491306105944196}
true_positives: {'0.3': 2251, '0.5': 2029, '0.7': 1125}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2744
communication: {frames: 160, mean_elements: 70753.43125, mean_bytes: 286619.3875, log2_volume: 16.11051249395791, mean_nonzero: 37392.675,
  log2_l0: 15.190468062063822, mean_value_elements: 68539.8, log2_value_elements: 16.064654361610373}
