checkpoint: /work/runs/lite12/bm2cp_dropout/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=camera,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.5247867346176057, '0.5': 0.2965782828885835, '0.7': 0.08986971147477996}
recall: {'0.3': 0.6049332794177112, '0.5': 0.4104326728669632, '0.7': 0.16012939749292357}
true_positives: {'0.3': 1496, '0.5': 1015, '0.7': 396}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2443
communication: {frames: 160, mean_elements: 199419.91875, mean_bytes: 807606.15625, log2_volume: 17.60544999273179, mean_nonzero: 109905.9875,
  log2_l0: 16.74591045855159, mean_value_elements: 193690.2, log2_value_elements: 17.563391435249066}
