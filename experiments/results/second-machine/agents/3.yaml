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
max_agents: 3
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8988259740758815, '0.5': 0.800652461793429, '0.7': 0.3871856872273418}
recall: {'0.3': 0.9308510638297872, '0.5': 0.8473813420621932, '0.7': 0.5077741407528642}
true_positives: {'0.3': 2275, '0.5': 2071, '0.7': 1241}
sort_order: global
num_frames: 160
num_gt: 2444
num_detections: 2796
communication: {frames: 160, mean_elements: 145526.6375, mean_bytes: 590085.65625, log2_volume: 17.150923725658362, mean_nonzero: 74620.63125,
  log2_l0: 16.187286944172012, mean_value_elements: 139759.2, log2_value_elements: 17.092583729652034}
