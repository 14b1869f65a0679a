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
ap: {'0.3': 0.8140444891336727, '0.5': 0.7318288689831303, '0.7': 0.36591356675546205}
recall: {'0.3': 0.8403967538322813, '0.5': 0.7655545536519387, '0.7': 0.4824165915238954}
true_positives: {'0.3': 1864, '0.5': 1698, '0.7': 1070}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 2305
communication: {frames: 120, mean_elements: 7223.366666666667, mean_bytes: 30668.783333333333, log2_volume: 12.818455689812774,
  mean_nonzero: 1617.775, log2_l0: 10.659795256486673, mean_value_elements: 3961.6, log2_value_elements: 11.951867504326902}
