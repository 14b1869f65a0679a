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
ap: {'0.3': 0.9063014135487051, '0.5': 0.8181094123186263, '0.7': 0.3991442184075018}
recall: {'0.3': 0.9320663162151234, '0.5': 0.8540234532955924, '0.7': 0.5151637687019814}
true_positives: {'0.3': 2305, '0.5': 2112, '0.7': 1274}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2844
communication: {frames: 160, mean_elements: 326775.41875, mean_bytes: 1320576.95, log2_volume: 18.31793993716986, mean_nonzero: 203457.2625,
  log2_l0: 17.63436625342662, mean_value_elements: 323406.6, log2_value_elements: 18.30298959570389}
