checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9256876579139501, '0.5': 0.9013125582269274, '0.7': 0.572019095995311}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9081946473476672, '0.5': 0.8807257363714205, '0.7': 0.5181815508452808}
  upper: {'0.3': 0.9445660281377748, '0.5': 0.9231179698728864, '0.7': 0.6269223624415491}
recall: {'0.3': 0.9367897727272727, '0.5': 0.9140625, '0.7': 0.6772017045454546}
true_positives: {'0.3': 2638, '0.5': 2574, '0.7': 1907}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3163
communication: {frames: 160, mean_elements: 21047.6, mean_bytes: 87122.325, log2_volume: 14.361368115667796, mean_nonzero: 11182.6125,
  log2_l0: 13.44896965185357, mean_value_elements: 19435.2, log2_value_elements: 14.246384333510251}
