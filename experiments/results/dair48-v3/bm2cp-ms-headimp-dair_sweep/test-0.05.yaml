checkpoint: /work/runs/dair48v3/bm2cp-ms-headimp-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9007497999980971, '0.5': 0.8648757067719545, '0.7': 0.5314136537522228}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8837183980672396, '0.5': 0.8440474752824753, '0.7': 0.4892204516233792}
  upper: {'0.3': 0.9176542928422748, '0.5': 0.8866119772000542, '0.7': 0.5743310569288137}
recall: {'0.3': 0.9169034090909091, '0.5': 0.8856534090909091, '0.7': 0.640625}
true_positives: {'0.3': 2582, '0.5': 2494, '0.7': 1804}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3189
communication: {frames: 160, mean_elements: 3744.875, mean_bytes: 15814.125, log2_volume: 11.870701848502373, mean_nonzero: 1514.26875,
  log2_l0: 10.56440555992223, mean_value_elements: 2656.8, log2_value_elements: 11.375473912615346}
