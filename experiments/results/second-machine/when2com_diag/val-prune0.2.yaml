checkpoint: /work/runs/lite12/when2com/checkpoints/step-00002880/model.safetensors
model: when2com
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: validate
collaboration: features/When2comFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.4727154020245938, '0.5': 0.3874482774143644, '0.7': 0.09564801986676978}
recall: {'0.3': 0.4950405770964833, '0.5': 0.43552750225428316, '0.7': 0.19972948602344454}
true_positives: {'0.3': 1098, '0.5': 966, '0.7': 443}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 1447
communication: {frames: 120, mean_elements: 1002755.8, mean_bytes: 4011023.2, log2_volume: 19.93553888013582, mean_nonzero: 628905.4916666667,
  log2_l0: 19.262483707840243, mean_value_elements: 1002702.4666666667, log2_value_elements: 19.935462145818473}
