checkpoint: /work/runs/lite12/early/checkpoints/step-00002880/model.safetensors
model: early
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: early
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9399945267340098, '0.5': 0.8844953346941713, '0.7': 0.503538411233784}
recall: {'0.3': 0.9510715729882734, '0.5': 0.9009300444803882, '0.7': 0.6219167003639304}
true_positives: {'0.3': 2352, '0.5': 2228, '0.7': 1538}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2722
communication: {frames: 160, mean_elements: 47525.3, mean_bytes: 190101.2, log2_volume: 15.536408113359547, mean_nonzero: 47511.78125,
  log2_l0: 15.535997674960997, mean_value_elements: 47525.3, log2_value_elements: 15.536408113359547}
