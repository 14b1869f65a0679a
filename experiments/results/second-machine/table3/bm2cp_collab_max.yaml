checkpoint: /work/runs/lite12/table3/bm2cp_collab_max/checkpoints/step-00001440/model.safetensors
model: bm2cp_collab_max
checkpoint_epoch: 6
checkpoint_step: 1440
dataset: /work/data/opv2v-lite
split: test
collaboration: features/MaxFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.5532668981277007, '0.5': 0.4502904054893093, '0.7': 0.18084796207017145}
recall: {'0.3': 0.7031945006065508, '0.5': 0.6109987868985038, '0.7': 0.33400727860897694}
true_positives: {'0.3': 1739, '0.5': 1511, '0.7': 826}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2676
communication: {frames: 160, mean_elements: 199591.60625, mean_bytes: 809214.2375, log2_volume: 17.6066915243899, mean_nonzero: 114699.86875,
  log2_l0: 16.80750421492889, mean_value_elements: 191887.8, log2_value_elements: 17.549903464036763}
