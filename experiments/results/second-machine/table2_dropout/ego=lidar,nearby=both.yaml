checkpoint: /work/runs/lite12/bm2cp_dropout/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=lidar,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8889154263798948, '0.5': 0.7825743444514899, '0.7': 0.34639204615625013}
recall: {'0.3': 0.9231702385766276, '0.5': 0.8289526890416499, '0.7': 0.4848362312980186}
true_positives: {'0.3': 2283, '0.5': 2050, '0.7': 1199}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2932
communication: {frames: 160, mean_elements: 199495.9875, mean_bytes: 807944.85, log2_volume: 17.606000203981843, mean_nonzero: 109911.11875,
  log2_l0: 16.745977812990528, mean_value_elements: 193698.0, log2_value_elements: 17.563449532120995}
