checkpoint: /work/runs/lite12/bm2cp_dropout/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=camera
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.822800787310159, '0.5': 0.7183523341637242, '0.7': 0.3255332201905161}
recall: {'0.3': 0.8528103517994339, '0.5': 0.7650626769106349, '0.7': 0.4468257177517186}
true_positives: {'0.3': 2109, '0.5': 1892, '0.7': 1105}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2621
communication: {frames: 160, mean_elements: 3284.175, mean_bytes: 14186.38125, log2_volume: 11.681315289032815, mean_nonzero: 759.7625,
  log2_l0: 9.569404695671897, mean_value_elements: 1278.0, log2_value_elements: 10.319672120946995}
