a: /work/runs/dair48v3/results/noise/bm2cp-ms-topk-dair-robust-0.6.npz
b: /work/runs/dair48v3/results/noise/bm2cp-ms-topk-dair-0.6.npz
metadata_a: {checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion + pose-corrected (lidar boxes), comm_range: 100.0,
  dataset: /work/data/dair-lite-48, max_agents: 2, max_cameras: null, model: bm2cp, noise_xy_std: 0.6, noise_yaw_std_deg: 0.6,
  pose_boxes: lidar, pose_correction: true, sensors: 'ego=both,nearby=both', split: test}
metadata_b: {checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp, noise_xy_std: 0.6, noise_yaw_std_deg: 0.6, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9275769417947868, '0.5': 0.8837928388268703, '0.7': 0.551293277381201}
ap_b: {'0.3': 0.9006136620025845, '0.5': 0.8326161016235024, '0.7': 0.43242591115860607}
difference: {'0.3': 0.026963279792202255, '0.5': 0.051176737203367906, '0.7': 0.11886736622259497}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.020003826507737636, '0.5': 0.03783109866765248, '0.7': 0.08764627215324894}
  upper: {'0.3': 0.03399233574191321, '0.5': 0.06338163058468262, '0.7': 0.14827532293365994}
  share_positive: {'0.3': 1.0, '0.5': 1.0, '0.7': 1.0}
