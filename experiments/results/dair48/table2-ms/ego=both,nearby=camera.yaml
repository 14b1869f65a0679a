checkpoint: /work/runs/dair48/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=camera
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.871119467605774, '0.5': 0.8327938881188097, '0.7': 0.4441555440460257}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8500443757850926, '0.5': 0.8069641464048605, '0.7': 0.40216499535563216}
  upper: {'0.3': 0.8916733758640278, '0.5': 0.8594618620405416, '0.7': 0.4947634032823765}
recall: {'0.3': 0.88671875, '0.5': 0.8533380681818182, '0.7': 0.5870028409090909}
true_positives: {'0.3': 2497, '0.5': 2403, '0.7': 1653}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3027
communication: {frames: 160, mean_elements: 935.84375, mean_bytes: 4081.21875, log2_volume: 9.870123864970767, mean_nonzero: 219.43125,
  log2_l0: 7.7776251895795125, mean_value_elements: 333.0, log2_value_elements: 8.379378367071261}
