a: /work/runs/dair48v3/results/bm2cp-ms-topk-dair_h0.5.npz
b: /work/runs/dair48v3/results/bm2cp_lidar_only-ms-topk-dair.npz
metadata_a: {checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
metadata_b: {checkpoint: /work/runs/dair48v3/bm2cp_lidar_only-ms-topk-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp_lidar_only, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false,
  sensors: 'ego=both,nearby=both', split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9295019409233168, '0.5': 0.891095121020854, '0.7': 0.5711573402975836}
ap_b: {'0.3': 0.9159374651112464, '0.5': 0.8818357120345257, '0.7': 0.5668475664767199}
difference: {'0.3': 0.013564475812070431, '0.5': 0.009259408986328266, '0.7': 0.004309773820863727}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.006367101390769191, '0.5': -0.0020658117295872832, '0.7': -0.031791865945141565}
  upper: {'0.3': 0.021884814933833686, '0.5': 0.020031992591678618, '0.7': 0.04208070104058731}
  share_positive: {'0.3': 1.0, '0.5': 0.944, '0.7': 0.58}
