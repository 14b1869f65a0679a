a: experiments/results/dair48-ms/predictions/where2comm.npz
b: experiments/results/dair48-ms/predictions/late.npz
metadata_a: {checkpoint: /work/runs/dair48v2/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: where2comm, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false,
  sensors: 'ego=both,nearby=both', split: test}
metadata_b: {checkpoint: /work/runs/dair48/no_fusion-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: no_fusion -> late, comm_range: 100.0, dataset: /work/data/dair-lite-48, max_agents: 2,
  max_cameras: null, model: no_fusion, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9347844856889918, '0.5': 0.9099047651737691, '0.7': 0.6181847283226215}
ap_b: {'0.3': 0.9221658624979773, '0.5': 0.8735554683267782, '0.7': 0.46763091423761827}
difference: {'0.3': 0.012618623191014477, '0.5': 0.03634929684699084, '0.7': 0.15055381408500323}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': -0.0012140297062433341, '0.5': 0.02118706139671587, '0.7': 0.11674844033636837}
  upper: {'0.3': 0.027562917460663496, '0.5': 0.05176910502021022, '0.7': 0.1918172190388578}
  share_positive: {'0.3': 0.959, '0.5': 1.0, '0.7': 1.0}
