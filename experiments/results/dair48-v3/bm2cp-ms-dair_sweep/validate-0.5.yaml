checkpoint: /work/runs/dair48v3/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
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
ap: {'0.3': 0.8934119450606518, '0.5': 0.8620355038812813, '0.7': 0.5587847714208756}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8616578287779861, '0.5': 0.8263485940877877, '0.7': 0.5131003104518762}
  upper: {'0.3': 0.9282698128255903, '0.5': 0.9041281232111665, '0.7': 0.6092429480895243}
recall: {'0.3': 0.9090262970859986, '0.5': 0.8798862828713575, '0.7': 0.6488983653162758}
true_positives: {'0.3': 1279, '0.5': 1238, '0.7': 913}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1535
communication: {frames: 80, mean_elements: 4104.875, mean_bytes: 17252.875, log2_volume: 12.003122574965811, mean_nonzero: 1534.9375,
  log2_l0: 10.58396419740687, mean_value_elements: 3120.8, log2_value_elements: 11.6077001881372}
