checkpoint: /work/runs/lite12/v2vnet/checkpoints/step-00002880/model.safetensors
model: v2vnet
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/V2VNetFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9354799539968195, '0.5': 0.9103354738027223, '0.7': 0.7327336969660427}
recall: {'0.3': 0.9514759401536595, '0.5': 0.9268095430651031, '0.7': 0.7824504650222402}
true_positives: {'0.3': 2353, '0.5': 2292, '0.7': 1935}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2858
communication: {frames: 160, mean_elements: 1572864.0, mean_bytes: 6291456.0, log2_volume: 20.584962500721158, mean_nonzero: 538667.66875,
  log2_l0: 19.039035950540455, mean_value_elements: 1572864.0, log2_value_elements: 20.584962500721158}
