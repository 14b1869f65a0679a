checkpoint: /work/runs/lite12/table3/bm2cp_collab_concat/checkpoints/step-00001440/model.safetensors
model: bm2cp_collab_concat
checkpoint_epoch: 6
checkpoint_step: 1440
dataset: /work/data/opv2v-lite
split: test
collaboration: features/ConcatFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.7120802294613087, '0.5': 0.5731345520310273, '0.7': 0.18301498258538618}
recall: {'0.3': 0.7848766680145572, '0.5': 0.6688232915487262, '0.7': 0.32713303679741207}
true_positives: {'0.3': 1941, '0.5': 1654, '0.7': 809}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2905
communication: {frames: 160, mean_elements: 200020.83125, mean_bytes: 810948.8375, log2_volume: 17.60979073231715, mean_nonzero: 90545.3125,
  log2_l0: 16.46635233482704, mean_value_elements: 192312.6, log2_value_elements: 17.553093763178104}
