checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.6
noise_yaw_std_deg: 0.6
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8756376766065448, '0.5': 0.743289397992126, '0.7': 0.3470891632526869}
recall: {'0.3': 0.9130610594419734, '0.5': 0.8018600889607764, '0.7': 0.471492114840275}
true_positives: {'0.3': 2258, '0.5': 1983, '0.7': 1166}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2859
communication: {frames: 160, mean_elements: 201338.49375, mean_bytes: 816265.8875, log2_volume: 17.619263500809677, mean_nonzero: 103770.0875,
  log2_l0: 16.663031110477185, mean_value_elements: 193633.8, log2_value_elements: 17.562971280541994}
