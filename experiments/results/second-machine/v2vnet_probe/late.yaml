checkpoint: /work/runs/lite12/v2vnet/checkpoints/step-00002880/model.safetensors
model: v2vnet
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/V2VNetFusion -> late
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8991357776845594, '0.5': 0.868132111732727, '0.7': 0.6154061166535911}
recall: {'0.3': 0.9579458147998382, '0.5': 0.9260008087343308, '0.7': 0.7428224828143954}
true_positives: {'0.3': 2369, '0.5': 2290, '0.7': 1837}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 3667
communication: {frames: 160, mean_elements: 287.8, mean_bytes: 1151.2, log2_volume: 8.168922781852936, mean_nonzero: 287.8,
  log2_l0: 8.168922781852936, mean_value_elements: 287.8, log2_value_elements: 8.168922781852936}
