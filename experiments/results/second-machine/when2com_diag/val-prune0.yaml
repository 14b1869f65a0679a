checkpoint: /work/runs/lite12/when2com/checkpoints/step-00002880/model.safetensors
model: when2com
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: validate
collaboration: features/When2comFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.4880719390629884, '0.5': 0.40267899324945017, '0.7': 0.10213798354392237}
recall: {'0.3': 0.5130748422001803, '0.5': 0.454463480613165, '0.7': 0.21505861136158702}
true_positives: {'0.3': 1138, '0.5': 1008, '0.7': 477}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 1507
communication: {frames: 120, mean_elements: 1310775.0, mean_bytes: 5243100.0, log2_volume: 20.321988631510365, mean_nonzero: 821555.1083333333,
  log2_l0: 19.64799782606091, mean_value_elements: 1310721.6666666667, log2_value_elements: 20.321929929367805}
