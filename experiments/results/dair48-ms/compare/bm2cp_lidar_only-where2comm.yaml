a: experiments/results/dair48-ms/predictions/bm2cp_lidar_only.npz
b: experiments/results/dair48-ms/predictions/where2comm.npz
metadata_a: {checkpoint: /work/runs/dair48v2/bm2cp_lidar_only-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp_lidar_only, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false,
  sensors: 'ego=both,nearby=both', split: test}
metadata_b: {checkpoint: /work/runs/dair48v2/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: where2comm, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false,
  sensors: 'ego=both,nearby=both', split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9217064042766618, '0.5': 0.8843775000437607, '0.7': 0.502787788945655}
ap_b: {'0.3': 0.9347844856889918, '0.5': 0.9099047651737691, '0.7': 0.6181847283226215}
difference: {'0.3': -0.013078081412329912, '0.5': -0.02552726513000836, '0.7': -0.11539693937696649}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': -0.022549534319762077, '0.5': -0.038609428803746126, '0.7': -0.15966892554100717}
  upper: {'0.3': -0.002377171841133299, '0.5': -0.009883075514728282, '0.7': -0.07687403609350328}
  share_positive: {'0.3': 0.01, '0.5': 0.0, '0.7': 0.0}
