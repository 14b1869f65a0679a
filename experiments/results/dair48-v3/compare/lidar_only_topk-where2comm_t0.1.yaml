a: /work/runs/dair48v3/results/bm2cp_lidar_only-ms-topk-dair.npz
b: /work/runs/dair48v3/results/where2comm-ms-dair_t0.1.npz
metadata_a: {checkpoint: /work/runs/dair48v3/bm2cp_lidar_only-ms-topk-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp_lidar_only, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false,
  sensors: 'ego=both,nearby=both', split: test}
metadata_b: {checkpoint: /work/runs/dair48v3/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: where2comm, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false,
  sensors: 'ego=both,nearby=both', split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9159374651112464, '0.5': 0.8818357120345257, '0.7': 0.5668475664767199}
ap_b: {'0.3': 0.9183208498934421, '0.5': 0.8897510739145623, '0.7': 0.5571384280900142}
difference: {'0.3': -0.0023833847821956855, '0.5': -0.007915361880036609, '0.7': 0.009709138386705618}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': -0.012069589001238834, '0.5': -0.02187722005201222, '0.7': -0.020711410095832165}
  upper: {'0.3': 0.008828805422668938, '0.5': 0.005495563837358227, '0.7': 0.04064183061033815}
  share_positive: {'0.3': 0.349, '0.5': 0.138, '0.7': 0.748}
