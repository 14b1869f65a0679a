a: /work/runs/dair48t3/results/table3/bm2cp.npz
b: /work/runs/dair48t3/results/table3/bm2cp_depth_none.npz
metadata_a: {checkpoint: /work/runs/dair48t3/table3/bm2cp/checkpoints/step-00001440/model.safetensors, checkpoint_epoch: 6,
  checkpoint_step: 1440, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
metadata_b: {checkpoint: /work/runs/dair48t3/table3/bm2cp_depth_none/checkpoints/step-00001440/model.safetensors, checkpoint_epoch: 6,
  checkpoint_step: 1440, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp_depth_none, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false,
  sensors: 'ego=both,nearby=both', split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.8822387684300144, '0.5': 0.831775983064992, '0.7': 0.44119368559928607}
ap_b: {'0.3': 0.8717575410293048, '0.5': 0.8337310418165846, '0.7': 0.43641973154986297}
difference: {'0.3': 0.010481227400709558, '0.5': -0.001955058751592631, '0.7': 0.004773954049423101}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': -0.0061064736794593875, '0.5': -0.01672590586877123, '0.7': -0.016819699941700923}
  upper: {'0.3': 0.02930723138123553, '0.5': 0.011713595159563144, '0.7': 0.023455311087594327}
  share_positive: {'0.3': 0.859, '0.5': 0.372, '0.7': 0.676}
