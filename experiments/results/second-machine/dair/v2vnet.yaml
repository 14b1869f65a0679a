checkpoint: /work/runs/dair12/v2vnet-dair/checkpoints/step-00002880/model.safetensors
model: v2vnet
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite
split: test
collaboration: features/V2VNetFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9370325506738075, '0.5': 0.9065479883883196, '0.7': 0.6795647921835088}
recall: {'0.3': 0.9437956204379562, '0.5': 0.9153284671532846, '0.7': 0.7485401459854014}
true_positives: {'0.3': 2586, '0.5': 2508, '0.7': 2051}
sort_order: global
num_frames: 160
num_gt: 2740
num_detections: 3030
communication: {frames: 160, mean_elements: 786432.0, mean_bytes: 3145728.0, log2_volume: 19.584962500721158, mean_nonzero: 286683.16875,
  log2_l0: 18.12909768046727, mean_value_elements: 786432.0, log2_value_elements: 19.584962500721158}
