a: experiments/results/dair48-ms/predictions/bm2cp.npz
b: experiments/results/dair48-ms/predictions/late.npz
metadata_a: {checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
metadata_b: {checkpoint: /work/runs/dair48/no_fusion-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: no_fusion -> late, comm_range: 100.0, dataset: /work/data/dair-lite-48, max_agents: 2,
  max_cameras: null, model: no_fusion, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9256876579139501, '0.5': 0.9013125582269274, '0.7': 0.572019095995311}
ap_b: {'0.3': 0.9221658624979773, '0.5': 0.8735554683267782, '0.7': 0.46763091423761827}
difference: {'0.3': 0.0035217954159728615, '0.5': 0.027757089900149134, '0.7': 0.10438818175769271}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': -0.010404819506450407, '0.5': 0.011447003927672368, '0.7': 0.05616453456100899}
  upper: {'0.3': 0.016826378489956002, '0.5': 0.04555380205019944, '0.7': 0.14630351009031464}
  share_positive: {'0.3': 0.709, '0.5': 1.0, '0.7': 1.0}
