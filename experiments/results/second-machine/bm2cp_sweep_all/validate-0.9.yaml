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
ap: {'0.3': 0.7876448153754506, '0.5': 0.7076367338211603, '0.7': 0.346983985843117}
recall: {'0.3': 0.8115419296663661, '0.5': 0.7389540126239855, '0.7': 0.4594229035166817}
true_positives: {'0.3': 1800, '0.5': 1639, '0.7': 1019}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 2195
communication: {frames: 120, mean_elements: 3241.516666666667, mean_bytes: 14577.183333333332, log2_volume: 11.662453275398196,
  mean_nonzero: 7.716666666666667, log2_l0: 2.947977787651718, mean_value_elements: 20.8, log2_value_elements: 4.37851162325373}
