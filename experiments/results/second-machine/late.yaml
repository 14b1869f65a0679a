checkpoint: bm2cp/pretrained/lite-no_fusion.safetensors
model: no_fusion
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: no_fusion -> late
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9032110691231365, '0.5': 0.8486769874067744, '0.7': 0.4332922383558643}
recall: {'0.3': 0.9583501819652245, '0.5': 0.9094217549534978, '0.7': 0.6077638495754145}
true_positives: {'0.3': 2370, '0.5': 2249, '0.7': 1503}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 3216
communication: {frames: 160, mean_elements: 268.85, mean_bytes: 1075.4, log2_volume: 8.070657661388106, mean_nonzero: 268.85,
  log2_l0: 8.070657661388106, mean_value_elements: 268.85, log2_value_elements: 8.070657661388106}
