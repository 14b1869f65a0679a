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
ap: {'0.3': 0.8907773618258583, '0.5': 0.7917358827776282, '0.7': 0.38877686872658745}
recall: {'0.3': 0.9251920744035584, '0.5': 0.8398706025070765, '0.7': 0.5066720582288718}
true_positives: {'0.3': 2288, '0.5': 2077, '0.7': 1253}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2845
communication: {frames: 160, mean_elements: 33964.10625, mean_bytes: 139874.2375, log2_volume: 15.05172327037174, mean_nonzero: 12458.3125,
  log2_l0: 13.604821045603506, mean_value_elements: 27967.8, log2_value_elements: 14.771479152708554}
