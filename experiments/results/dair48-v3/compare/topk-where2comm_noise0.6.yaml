a: /work/runs/dair48v3/results/noise/bm2cp-ms-topk-dair-0.6.npz
b: /work/runs/dair48v3/results/noise/where2comm-ms-dair-0.6.npz
metadata_a: {checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp, noise_xy_std: 0.6, noise_yaw_std_deg: 0.6, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
metadata_b: {checkpoint: /work/runs/dair48v3/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: where2comm, noise_xy_std: 0.6, noise_yaw_std_deg: 0.6, pose_correction: false,
  sensors: 'ego=both,nearby=both', split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9006136620025845, '0.5': 0.8326161016235024, '0.7': 0.43242591115860607}
ap_b: {'0.3': 0.8832925334281028, '0.5': 0.7951202719634256, '0.7': 0.386550859459876}
difference: {'0.3': 0.01732112857448176, '0.5': 0.03749582966007681, '0.7': 0.045875051698730074}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.003878130522017248, '0.5': 0.020304087537112447, '0.7': 0.021782807118979973}
  upper: {'0.3': 0.03283269066880279, '0.5': 0.05606484718278317, '0.7': 0.06983466646205551}
  share_positive: {'0.3': 0.996, '0.5': 0.999, '0.7': 1.0}
