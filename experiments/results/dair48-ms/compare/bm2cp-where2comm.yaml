a: experiments/results/dair48-ms/predictions/bm2cp.npz
b: experiments/results/dair48-ms/predictions/where2comm.npz
metadata_a: {checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
metadata_b: {checkpoint: /work/runs/dair48v2/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: where2comm, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false,
  sensors: 'ego=both,nearby=both', split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9256876579139501, '0.5': 0.9013125582269274, '0.7': 0.572019095995311}
ap_b: {'0.3': 0.9347844856889918, '0.5': 0.9099047651737691, '0.7': 0.6181847283226215}
difference: {'0.3': -0.009096827775041616, '0.5': -0.008592206946841707, '0.7': -0.046165632327310524}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': -0.017193588228092176, '0.5': -0.022602245571658366, '0.7': -0.0873166580593022}
  upper: {'0.3': -0.0009504573407989547, '0.5': 0.004335210133231056, '0.7': -0.014321032701170296}
  share_positive: {'0.3': 0.016, '0.5': 0.1, '0.7': 0.001}
