a: /work/runs/dair48v3/results/bm2cp-ms-topk-dair.npz
b: /work/runs/dair48v3/results/bm2cp-ms-dair.npz
metadata_a: {checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
metadata_b: {checkpoint: /work/runs/dair48v3/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9314764860050402, '0.5': 0.8945725032366232, '0.7': 0.5776228392901708}
ap_b: {'0.3': 0.9221192913983673, '0.5': 0.8856389956847883, '0.7': 0.5444721109222297}
difference: {'0.3': 0.009357194606672836, '0.5': 0.008933507551834863, '0.7': 0.033150728367941085}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.002080230409556284, '0.5': -0.006779585141308537, '0.7': -0.0013622225321633429}
  upper: {'0.3': 0.016375818750691263, '0.5': 0.024341850063043374, '0.7': 0.06356689916933926}
  share_positive: {'0.3': 0.995, '0.5': 0.866, '0.7': 0.968}
