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
max_agents: 1
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8266693951256248, '0.5': 0.7159238179795078, '0.7': 0.3152489242018107}
recall: {'0.3': 0.9309039280643635, '0.5': 0.8343587316611453, '0.7': 0.47468054898248935}
true_positives: {'0.3': 1967, '0.5': 1763, '0.7': 1003}
sort_order: global
num_frames: 160
num_gt: 2113
num_detections: 2573
communication: {frames: 160, mean_elements: 0.0, mean_bytes: 0.0, log2_volume: 0.0, mean_nonzero: 0.0, log2_l0: 0.0, mean_value_elements: 0.0,
  log2_value_elements: 0.0}
