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
ap: {'0.3': 0.8895884162571219, '0.5': 0.7968006743759645, '0.7': 0.3829510763325701}
recall: {'0.3': 0.914678528103518, '0.5': 0.8350181965224424, '0.7': 0.5006065507480792}
true_positives: {'0.3': 2262, '0.5': 2065, '0.7': 1238}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2836
communication: {frames: 160, mean_elements: 7665.425, mean_bytes: 30977.8, log2_volume: 12.904150067204263, mean_nonzero: 3313.75625,
  log2_l0: 11.694251770791363, mean_value_elements: 7586.4, log2_value_elements: 12.889199725738292}
