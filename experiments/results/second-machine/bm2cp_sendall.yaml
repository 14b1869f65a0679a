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
ap: {'0.3': 0.9021402276849928, '0.5': 0.8119936112513202, '0.7': 0.40886258197519354}
recall: {'0.3': 0.9280226445612616, '0.5': 0.8511928831378892, '0.7': 0.5208249090173878}
true_positives: {'0.3': 2295, '0.5': 2105, '0.7': 1288}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2712
communication: {frames: 160, mean_elements: 1594952.975, mean_bytes: 6448200.3875, log2_volume: 20.605082458057634, mean_nonzero: 982725.33125,
  log2_l0: 19.906428718453796, mean_value_elements: 1572864.0, log2_value_elements: 20.584962500721158}
