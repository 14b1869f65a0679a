a: experiments/results/dair48-ms/predictions/bm2cp_dropout.npz
b: experiments/results/dair48-ms/predictions/bm2cp.npz
metadata_a: {checkpoint: /work/runs/dair48v2/bm2cp_dropout-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
metadata_b: {checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9224213564833993, '0.5': 0.8767695489442466, '0.7': 0.5401523603382214}
ap_b: {'0.3': 0.9256876579139501, '0.5': 0.9013125582269274, '0.7': 0.572019095995311}
difference: {'0.3': -0.003266301430550844, '0.5': -0.024543009282680717, '0.7': -0.03186673565708953}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': -0.010124610598586032, '0.5': -0.03663380580376869, '0.7': -0.06617768963801894}
  upper: {'0.3': 0.004109836492567741, '0.5': -0.013190260944421361, '0.7': 0.0012070275875922958}
  share_positive: {'0.3': 0.204, '0.5': 0.0, '0.7': 0.03}
