a: experiments/results/dair48-ms/predictions/attention.npz
b: /work/main/experiments/results/dair48/predictions/attention.npz
metadata_a: {checkpoint: /work/runs/dair48/attention-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: attention, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
metadata_b: {checkpoint: /work/runs/dair48/attention-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48, max_agents: 2,
  max_cameras: null, model: attention, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9398813494588827, '0.5': 0.9113120555859068, '0.7': 0.5458580448426468}
ap_b: {'0.3': 0.9339911870304489, '0.5': 0.889939540884862, '0.7': 0.5331900700749079}
difference: {'0.3': 0.005890162428433765, '0.5': 0.02137251470104473, '0.7': 0.012667974767738843}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': -0.009818982848675722, '0.5': 0.0009683162467420397, '0.7': -0.01739606459449469}
  upper: {'0.3': 0.02213559006862936, '0.5': 0.041848077926485795, '0.7': 0.04051466097983108}
  share_positive: {'0.3': 0.765, '0.5': 0.977, '0.7': 0.808}
