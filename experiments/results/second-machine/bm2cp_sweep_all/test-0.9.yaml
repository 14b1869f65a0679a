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
ap: {'0.3': 0.832157459182981, '0.5': 0.7336554525020993, '0.7': 0.35258734434583683}
recall: {'0.3': 0.8596845936109988, '0.5': 0.7775980590376061, '0.7': 0.46906591184795793}
true_positives: {'0.3': 2126, '0.5': 1923, '0.7': 1160}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2589
communication: {frames: 160, mean_elements: 5785.0, mean_bytes: 25995.7875, log2_volume: 12.498101243994853, mean_nonzero: 29.28125,
  log2_l0: 4.8719052376591865, mean_value_elements: 79.2, log2_value_elements: 6.307428525192248}
