checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: validate
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8444235830349014, '0.5': 0.7590402692866338, '0.7': 0.39713382438397865}
recall: {'0.3': 0.8737601442741209, '0.5': 0.7980162308385933, '0.7': 0.5148782687105501}
true_positives: {'0.3': 1938, '0.5': 1770, '0.7': 1142}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 2409
communication: {frames: 120, mean_elements: 27826.975, mean_bytes: 113932.85, log2_volume: 14.764196465017458, mean_nonzero: 10581.833333333334,
  log2_l0: 13.36930197975878, mean_value_elements: 24352.8, log2_value_elements: 14.571800037437319}
