checkpoint: /work/runs/lite12/table3/bm2cp_modal_equal/checkpoints/step-00001440/model.safetensors
model: bm2cp_modal_equal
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
ap: {'0.3': 0.7322088709361512, '0.5': 0.5945696987834392, '0.7': 0.2201465341463312}
recall: {'0.3': 0.8034775576223211, '0.5': 0.6809543065103114, '0.7': 0.3372422159320663}
true_positives: {'0.3': 1987, '0.5': 1684, '0.7': 834}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2716
communication: {frames: 160, mean_elements: 200084.4875, mean_bytes: 811206.0875, log2_volume: 17.61024979423244, mean_nonzero: 108393.4625,
  log2_l0: 16.72591822095104, mean_value_elements: 192375.6, log2_value_elements: 17.553566300616936}
