checkpoint: /work/runs/lite12/where2comm/checkpoints/step-00002880/model.safetensors
model: where2comm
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
ap: {'0.3': 0.8269919330520991, '0.5': 0.7612848510128828, '0.7': 0.3770610805187643}
recall: {'0.3': 0.8480613165013525, '0.5': 0.7894499549143372, '0.7': 0.5063119927862939}
true_positives: {'0.3': 1881, '0.5': 1751, '0.7': 1123}
sort_order: global
num_frames: 120
num_gt: 2218
num_detections: 2363
communication: {frames: 120, mean_elements: 6503.041666666667, mean_bytes: 26280.333333333332, log2_volume: 12.666898952189419,
  mean_nonzero: 2777.6583333333333, log2_l0: 11.43965343577393, mean_value_elements: 6436.0, log2_value_elements: 12.651948610723446}
