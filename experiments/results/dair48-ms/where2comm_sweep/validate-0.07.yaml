checkpoint: /work/runs/dair48v2/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9115165280729568, '0.5': 0.8808867732739125, '0.7': 0.5676623569896834}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8867667462598365, '0.5': 0.854948164544698, '0.7': 0.5038792555847641}
  upper: {'0.3': 0.9438378812479705, '0.5': 0.9101246138201873, '0.7': 0.6293036299297128}
recall: {'0.3': 0.9282160625444208, '0.5': 0.8997867803837953, '0.7': 0.6695095948827292}
true_positives: {'0.3': 1306, '0.5': 1266, '0.7': 942}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1593
communication: {frames: 80, mean_elements: 13259.8125, mean_bytes: 54646.5, log2_volume: 13.694772754756157, mean_nonzero: 5856.7625,
  log2_l0: 12.515887676972008, mean_value_elements: 12858.0, log2_value_elements: 13.650378635397704}
