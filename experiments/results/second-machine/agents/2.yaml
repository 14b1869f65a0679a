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
max_agents: 2
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9008567014820086, '0.5': 0.8016235049215994, '0.7': 0.3836893917075417}
recall: {'0.3': 0.931275720164609, '0.5': 0.8477366255144033, '0.7': 0.5049382716049383}
true_positives: {'0.3': 2263, '0.5': 2060, '0.7': 1227}
sort_order: global
num_frames: 160
num_gt: 2430
num_detections: 2773
communication: {frames: 160, mean_elements: 84338.20625, mean_bytes: 341982.5625, log2_volume: 16.363898717484386, mean_nonzero: 42577.60625,
  log2_l0: 15.377807222051485, mean_value_elements: 80983.8, log2_value_elements: 16.305345719680787}
