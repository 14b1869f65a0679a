checkpoint: /work/runs/lite12/table3/bm2cp_depth_none/checkpoints/step-00001440/model.safetensors
model: bm2cp_depth_none
checkpoint_epoch: 6
checkpoint_step: 1440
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
ap: {'0.3': 0.7696035342036285, '0.5': 0.6397648106012219, '0.7': 0.27295244511603534}
recall: {'0.3': 0.831783259199353, '0.5': 0.7213910230489284, '0.7': 0.38657501010917916}
true_positives: {'0.3': 2057, '0.5': 1784, '0.7': 956}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2811
communication: {frames: 160, mean_elements: 195432.56875, mean_bytes: 789789.35, log2_volume: 17.57631138626068, mean_nonzero: 107929.6,
  log2_l0: 16.719731056749854, mean_value_elements: 193417.8, log2_value_elements: 17.561361044794708}
