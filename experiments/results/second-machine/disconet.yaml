checkpoint: /work/runs/lite12/disconet/checkpoints/step-00002880/model.safetensors
model: disconet
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/DiscoFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.859235309684551, '0.5': 0.7793641819297394, '0.7': 0.4154715936746853}
recall: {'0.3': 0.9025475131419328, '0.5': 0.8305701577031945, '0.7': 0.5321471896482005}
true_positives: {'0.3': 2232, '0.5': 2054, '0.7': 1316}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2838
communication: {frames: 160, mean_elements: 1572864.0, mean_bytes: 6291456.0, log2_volume: 20.584962500721158, mean_nonzero: 943073.64375,
  log2_l0: 19.84701090845967, mean_value_elements: 1572864.0, log2_value_elements: 20.584962500721158}
