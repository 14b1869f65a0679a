checkpoint: /work/runs/lite12/concat/checkpoints/step-00002880/model.safetensors
model: concat
checkpoint_epoch: 12
checkpoint_step: 2880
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
ap: {'0.3': 0.8689360689964086, '0.5': 0.7577002659207068, '0.7': 0.30101827373071505}
recall: {'0.3': 0.9021431459765467, '0.5': 0.8038819247877073, '0.7': 0.4298422968054994}
true_positives: {'0.3': 2231, '0.5': 1988, '0.7': 1063}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2866
communication: {frames: 160, mean_elements: 1572864.0, mean_bytes: 6291456.0, log2_volume: 20.584962500721158, mean_nonzero: 673792.59375,
  log2_l0: 19.361945045047165, mean_value_elements: 1572864.0, log2_value_elements: 20.584962500721158}
