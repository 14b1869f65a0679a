checkpoint: /work/runs/lite12/when2com/checkpoints/step-00002880/model.safetensors
model: when2com
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/When2comFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.6383425350667704, '0.5': 0.5657220365409278, '0.7': 0.2664171022461575}
recall: {'0.3': 0.6866154468257177, '0.5': 0.6283865750101092, '0.7': 0.39627982207844725}
true_positives: {'0.3': 1698, '0.5': 1554, '0.7': 980}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2313
communication: {frames: 160, mean_elements: 811074.0, mean_bytes: 3244296.0, log2_volume: 19.629474022125564, mean_nonzero: 510219.425,
  log2_l0: 18.960758300499293, mean_value_elements: 811010.0, log2_value_elements: 19.629360177857738}
