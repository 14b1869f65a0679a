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
ap: {'0.3': 0.8914645968050385, '0.5': 0.7906971369240032, '0.7': 0.3890522212480062}
recall: {'0.3': 0.9255964415689446, '0.5': 0.838657501010918, '0.7': 0.507076425394258}
true_positives: {'0.3': 2289, '0.5': 2074, '0.7': 1254}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2827
communication: {frames: 160, mean_elements: 26930.39375, mean_bytes: 111449.3375, log2_volume: 14.71694770322563, mean_nonzero: 9092.0125,
  log2_l0: 13.15038395228415, mean_value_elements: 21006.6, log2_value_elements: 14.358555054645725}
