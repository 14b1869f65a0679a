checkpoint: /work/runs/lite12/bm2cp_dropout/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=lidar,nearby=lidar
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8820171113327758, '0.5': 0.7660831840347817, '0.7': 0.3378790464103276}
recall: {'0.3': 0.9142741609381319, '0.5': 0.8135867367569753, '0.7': 0.4702790133441165}
true_positives: {'0.3': 2261, '0.5': 2012, '0.7': 1163}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2903
communication: {frames: 160, mean_elements: 13831.59375, mean_bytes: 55896.75, log2_volume: 13.75567978063278, mean_nonzero: 6253.04375,
  log2_l0: 12.610342895895979, mean_value_elements: 13689.0, log2_value_elements: 13.74072943916681}
