a: /work/runs/dair48v3/results/bm2cp-ms-topk-dair.npz
b: experiments/results/dair48-ms/predictions/bm2cp.npz
metadata_a: {checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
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
ap_a: {'0.3': 0.9314764860050402, '0.5': 0.8945725032366232, '0.7': 0.5776228392901708}
ap_b: {'0.3': 0.9256876579139501, '0.5': 0.9013125582269274, '0.7': 0.572019095995311}
difference: {'0.3': 0.005788828091090048, '0.5': -0.006740054990304167, '0.7': 0.005603743294859798}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': -0.001964301277646529, '0.5': -0.021941120515480854, '0.7': -0.02950212798867998}
  upper: {'0.3': 0.014164845380870377, '0.5': 0.009173894330679834, '0.7': 0.04630141463893088}
  share_positive: {'0.3': 0.93, '0.5': 0.186, '0.7': 0.65}
