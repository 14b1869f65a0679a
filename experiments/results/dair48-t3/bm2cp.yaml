checkpoint: /work/runs/dair48t3/table3/bm2cp/checkpoints/step-00001440/model.safetensors
model: bm2cp
checkpoint_epoch: 6
checkpoint_step: 1440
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
ap: {'0.3': 0.8822387684300144, '0.5': 0.831775983064992, '0.7': 0.44119368559928607}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8547472206904146, '0.5': 0.8030579554492651, '0.7': 0.4053614022303585}
  upper: {'0.3': 0.9112662487830482, '0.5': 0.8606635484129278, '0.7': 0.4816282736412978}
recall: {'0.3': 0.9098011363636364, '0.5': 0.8650568181818182, '0.7': 0.5763494318181818}
true_positives: {'0.3': 2562, '0.5': 2436, '0.7': 1623}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3281
communication: {frames: 160, mean_elements: 19368.725, mean_bytes: 80203.325, log2_volume: 14.241441367217059, mean_nonzero: 11348.30625,
  log2_l0: 13.470189368953825, mean_value_elements: 17807.2, log2_value_elements: 14.120173064788167}
