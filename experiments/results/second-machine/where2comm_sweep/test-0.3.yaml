checkpoint: /work/runs/lite12/where2comm/checkpoints/step-00002880/model.safetensors
model: where2comm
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
ap: {'0.3': 0.8246257603224862, '0.5': 0.7443100812442736, '0.7': 0.3432420719445678}
recall: {'0.3': 0.8520016174686615, '0.5': 0.7812373635260816, '0.7': 0.46057420137484834}
true_positives: {'0.3': 2107, '0.5': 1932, '0.7': 1139}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2633
communication: {frames: 160, mean_elements: 235.83125, mean_bytes: 953.05, log2_volume: 7.881611092285957, mean_nonzero: 97.6,
  log2_l0: 6.608809242675524, mean_value_elements: 233.4, log2_value_elements: 7.866660750819986}
