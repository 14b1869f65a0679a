checkpoint: /work/runs/dair48/bm2cp-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=camera,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.17874357823176734, '0.5': 0.13651541749331797, '0.7': 0.025870290171035034}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.1261850011769839, '0.5': 0.09170140791081707, '0.7': 0.012334995663841308}
  upper: {'0.3': 0.22823685166926896, '0.5': 0.17752029080638576, '0.7': 0.043639365395595306}
recall: {'0.3': 0.2713068181818182, '0.5': 0.22407670454545456, '0.7': 0.08167613636363637}
true_positives: {'0.3': 764, '0.5': 631, '0.7': 230}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 1707
communication: {frames: 160, mean_elements: 53952.975, mean_bytes: 218226.05625, log2_volume: 15.71941489254193, mean_nonzero: 19439.275,
  log2_l0: 14.246686793276623, mean_value_elements: 52988.4, log2_value_elements: 15.693388944996085}
