checkpoint: /work/runs/lite12/bm2cp_dropout/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.8839696977146357, '0.5': 0.7751286823640455, '0.7': 0.35783474341231913}
recall: {'0.3': 0.9199353012535382, '0.5': 0.8236959158916296, '0.7': 0.490497371613425}
true_positives: {'0.3': 2275, '0.5': 2037, '0.7': 1213}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2857
communication: {frames: 160, mean_elements: 201420.6625, mean_bytes: 816605.8875, log2_volume: 17.61985216253441, mean_nonzero: 109911.11875,
  log2_l0: 16.745977812990528, mean_value_elements: 193698.0, log2_value_elements: 17.563449532120995}
