checkpoint: /work/runs/dair48v3/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: validate
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9053606453434382, '0.5': 0.8771602296451155, '0.7': 0.594604120614131}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8760785125026115, '0.5': 0.840297146529239, '0.7': 0.5371876873571252}
  upper: {'0.3': 0.9428094646501963, '0.5': 0.9208264452972015, '0.7': 0.6467399416861893}
recall: {'0.3': 0.92181947405828, '0.5': 0.8948116560056859, '0.7': 0.6929637526652452}
true_positives: {'0.3': 1297, '0.5': 1259, '0.7': 975}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1574
communication: {frames: 80, mean_elements: 169069.725, mean_bytes: 696772.2, log2_volume: 17.367258816604803, mean_nonzero: 99913.1125,
  log2_l0: 16.608386407890695, mean_value_elements: 163946.4, log2_value_elements: 17.32286469724635}
