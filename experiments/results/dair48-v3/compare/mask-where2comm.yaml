a: /work/runs/dair48v3/results/bm2cp-ms-dair.npz
b: /work/runs/dair48v3/results/where2comm-ms-dair.npz
metadata_a: {checkpoint: /work/runs/dair48v3/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
metadata_b: {checkpoint: /work/runs/dair48v3/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: where2comm, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false,
  sensors: 'ego=both,nearby=both', split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9221192913983673, '0.5': 0.8856389956847883, '0.7': 0.5444721109222297}
ap_b: {'0.3': 0.9319600607231648, '0.5': 0.9088371033335547, '0.7': 0.5977236505412755}
difference: {'0.3': -0.009840769324797494, '0.5': -0.023198107648766397, '0.7': -0.05325153961904583}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': -0.01826279191263026, '0.5': -0.03295614136028614, '0.7': -0.07652632358932174}
  upper: {'0.3': -0.0005259089830937538, '0.5': -0.012835928929883278, '0.7': -0.02903116853474349}
  share_positive: {'0.3': 0.015, '0.5': 0.0, '0.7': 0.0}
