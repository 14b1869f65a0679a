a: /work/runs/dair48v3/results/bm2cp-ms-topk-dair.npz
b: /work/runs/dair48v3/results/where2comm-ms-dair.npz
metadata_a: {checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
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
ap_a: {'0.3': 0.9314764860050402, '0.5': 0.8945725032366232, '0.7': 0.5776228392901708}
ap_b: {'0.3': 0.9319600607231648, '0.5': 0.9088371033335547, '0.7': 0.5977236505412755}
difference: {'0.3': -0.00048357471812465747, '0.5': -0.014264600096931535, '0.7': -0.020100811251104744}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': -0.007086599082903677, '0.5': -0.02722987771078352, '0.7': -0.04258608256567194}
  upper: {'0.3': 0.008103836442242114, '0.5': -0.002180496576887462, '0.7': 0.006059250272686086}
  share_positive: {'0.3': 0.451, '0.5': 0.012, '0.7': 0.069}
