checkpoint: /work/runs/lite12/table3/bm2cp_modal_none/checkpoints/step-00001440/model.safetensors
model: bm2cp_modal_none
checkpoint_epoch: 6
checkpoint_step: 1440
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
ap: {'0.3': 0.7549893046640217, '0.5': 0.6289504376848103, '0.7': 0.3114906045308889}
recall: {'0.3': 0.8236959158916296, '0.5': 0.7116862110796603, '0.7': 0.41447634452082494}
true_positives: {'0.3': 2037, '0.5': 1760, '0.7': 1025}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2750
communication: {frames: 160, mean_elements: 199302.425, mean_bytes: 808045.5875, log2_volume: 17.60459973862377, mean_nonzero: 108186.1875,
  log2_l0: 16.723156791556377, mean_value_elements: 191601.6, log2_value_elements: 17.547750083018354}
