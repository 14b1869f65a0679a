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
ap: {'0.3': 0.8609518343969127, '0.5': 0.7649096495799083, '0.7': 0.3772958957446597}
recall: {'0.3': 0.8900121310149616, '0.5': 0.8099474322684997, '0.7': 0.4937323089365144}
true_positives: {'0.3': 2201, '0.5': 2003, '0.7': 1221}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2685
communication: {frames: 160, mean_elements: 10463.43125, mean_bytes: 44902.4375, log2_volume: 13.353068408534728, mean_nonzero: 1934.58125,
  log2_l0: 10.917805606108253, mean_value_elements: 4709.4, log2_value_elements: 12.201327549985484}
