checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.2
noise_yaw_std_deg: 0.2
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8911779511288365, '0.5': 0.784475583979698, '0.7': 0.38605916362460274}
recall: {'0.3': 0.9239789729073999, '0.5': 0.8329963606955115, '0.7': 0.5034371209057824}
true_positives: {'0.3': 2285, '0.5': 2060, '0.7': 1245}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2823
communication: {frames: 160, mean_elements: 201355.18125, mean_bytes: 816339.86875, log2_volume: 17.619383070472686, mean_nonzero: 103764.04375,
  log2_l0: 16.662947082967076, mean_value_elements: 193636.2, log2_value_elements: 17.56298916195857}
