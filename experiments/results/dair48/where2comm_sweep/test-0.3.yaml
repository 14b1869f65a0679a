checkpoint: /work/runs/dair48/where2comm-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8838753137907831, '0.5': 0.8460101374337798, '0.7': 0.4463279896257374}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8583168791002649, '0.5': 0.8199623141305936, '0.7': 0.3999634761476571}
  upper: {'0.3': 0.9112874042336161, '0.5': 0.8753306144642116, '0.7': 0.4947089608565769}
recall: {'0.3': 0.8977272727272727, '0.5': 0.8629261363636364, '0.7': 0.5916193181818182}
true_positives: {'0.3': 2528, '0.5': 2430, '0.7': 1666}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3064
communication: {frames: 160, mean_elements: 135.19375, mean_bytes: 546.35, log2_volume: 7.07888464722007, mean_nonzero: 43.90625,
  log2_l0: 5.456354415108288, mean_value_elements: 133.8, log2_value_elements: 7.063934305754099}
