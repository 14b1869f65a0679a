checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion -> late
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9094222488387975, '0.5': 0.857325544257315, '0.7': 0.4701206447818657}
recall: {'0.3': 0.9567327133036797, '0.5': 0.9082086534573393, '0.7': 0.6154468257177517}
true_positives: {'0.3': 2366, '0.5': 2246, '0.7': 1522}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 3088
communication: {frames: 160, mean_elements: 5967.925, mean_bytes: 26724.1875, log2_volume: 12.543013689757926, mean_nonzero: 262.95,
  log2_l0: 8.038644686593331, mean_value_elements: 262.95, log2_value_elements: 8.038644686593331}
