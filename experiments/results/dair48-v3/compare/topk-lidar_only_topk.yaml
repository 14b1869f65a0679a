a: /work/runs/dair48v3/results/bm2cp-ms-topk-dair.npz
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
ap_a: {'0.3': 0.9314764860050402, '0.5': 0.8945725032366232, '0.7': 0.5776228392901708}
ap_b: {'0.3': 0.9159374651112464, '0.5': 0.8818357120345257, '0.7': 0.5668475664767199}
difference: {'0.3': 0.015539020893793776, '0.5': 0.012736791202097475, '0.7': 0.01077527281345092}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.008895729951364525, '0.5': 0.002380861896115076, '0.7': -0.0235073321337942}
  upper: {'0.3': 0.022881946546513723, '0.5': 0.02292205171100462, '0.7': 0.04973282078951442}
  share_positive: {'0.3': 1.0, '0.5': 0.992, '0.7': 0.717}
