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
ap: {'0.3': 0.8468581095707712, '0.5': 0.7479388468139411, '0.7': 0.3595014854155887}
recall: {'0.3': 0.8754549130610595, '0.5': 0.7925596441568945, '0.7': 0.4775576223210675}
true_positives: {'0.3': 2165, '0.5': 1960, '0.7': 1181}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2630
communication: {frames: 160, mean_elements: 7003.5625, mean_bytes: 30920.2875, log2_volume: 12.773873248674235, mean_nonzero: 491.39375,
  log2_l0: 8.94073569806221, mean_value_elements: 1285.2, log2_value_elements: 10.32777717058405}
