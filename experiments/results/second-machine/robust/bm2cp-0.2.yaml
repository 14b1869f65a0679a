checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion + pose-corrected (lidar boxes)
noise_xy_std: 0.2
noise_yaw_std_deg: 0.2
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: true
pose_boxes: lidar
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8925716158672365, '0.5': 0.7856150148651265, '0.7': 0.3856394430853993}
recall: {'0.3': 0.9243833400727861, '0.5': 0.8334007278608977, '0.7': 0.5062676910634857}
true_positives: {'0.3': 2286, '0.5': 2061, '0.7': 1252}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2805
communication: {frames: 160, mean_elements: 201551.8625, mean_bytes: 817129.275, log2_volume: 17.62079158934051, mean_nonzero: 103764.925,
  log2_l0: 16.662959335473438, mean_value_elements: 193636.8, log2_value_elements: 17.562993632278083}
pose_errors: {collaborators: 320, xy_error_before_m: 0.2515021703025261, yaw_error_before_deg: 0.16155476164373023, xy_error_after_m: 0.19674330029358297,
  yaw_error_after_deg: 0.19053353895823713}
