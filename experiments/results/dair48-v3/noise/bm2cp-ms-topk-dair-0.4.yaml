checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.4
noise_yaw_std_deg: 0.4
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9172117027295501, '0.5': 0.861608145555488, '0.7': 0.4797303558352246}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9009724703574251, '0.5': 0.8411143438870426, '0.7': 0.4456294572306469}
  upper: {'0.3': 0.933852266127402, '0.5': 0.8844713454668893, '0.7': 0.5120527349459589}
recall: {'0.3': 0.9307528409090909, '0.5': 0.8821022727272727, '0.7': 0.6178977272727273}
true_positives: {'0.3': 2621, '0.5': 2484, '0.7': 1740}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3218
communication: {frames: 160, mean_elements: 19378.89375, mean_bytes: 80246.0375, log2_volume: 14.242198595971088, mean_nonzero: 10839.6125,
  log2_l0: 13.404025562964414, mean_value_elements: 17815.0, log2_value_elements: 14.120804863020663}
