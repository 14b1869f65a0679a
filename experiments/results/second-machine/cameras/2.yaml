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
max_cameras: 2
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8900840960977991, '0.5': 0.7856099004536387, '0.7': 0.3552471278588869}
recall: {'0.3': 0.9150828952689042, '0.5': 0.8265264860493328, '0.7': 0.4872624342903356}
true_positives: {'0.3': 2263, '0.5': 2044, '0.7': 1205}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2778
communication: {frames: 160, mean_elements: 101729.375, mean_bytes: 412430.56875, log2_volume: 16.63437680110136, mean_nonzero: 54529.99375,
  log2_l0: 15.73476236965097, mean_value_elements: 97837.2, log2_value_elements: 16.578095495557864}
