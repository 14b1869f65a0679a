a: experiments/results/dair48-ms/predictions/bm2cp_dropout.npz
b: experiments/results/dair48-ms/predictions/bm2cp_dropout_nocam.npz
metadata_a: {checkpoint: /work/runs/dair48v2/bm2cp_dropout-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
metadata_b: {checkpoint: /work/runs/dair48v2/bm2cp_dropout-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=lidar,nearby=lidar',
  split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9224213564833993, '0.5': 0.8767695489442466, '0.7': 0.5401523603382214}
ap_b: {'0.3': 0.9189603907064254, '0.5': 0.8728173132242585, '0.7': 0.5216460794611241}
difference: {'0.3': 0.0034609657769738567, '0.5': 0.003952235719988151, '0.7': 0.01850628087709738}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': -0.0002521625348809422, '0.5': -0.0004909128606251223, '0.7': 0.007871017057309386}
  upper: {'0.3': 0.0075137845966680265, '0.5': 0.0084829407383202, '0.7': 0.028400827468288065}
  share_positive: {'0.3': 0.964, '0.5': 0.955, '0.7': 0.998}
