a: experiments/results/dair48-ms/predictions/bm2cp_dropout.npz
b: experiments/results/dair48-ms/predictions/where2comm.npz
metadata_a: {checkpoint: /work/runs/dair48v2/bm2cp_dropout-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: bm2cp, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false, sensors: 'ego=both,nearby=both',
  split: test}
metadata_b: {checkpoint: /work/runs/dair48v2/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: where2comm, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false,
  sensors: 'ego=both,nearby=both', split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9224213564833993, '0.5': 0.8767695489442466, '0.7': 0.5401523603382214}
ap_b: {'0.3': 0.9347844856889918, '0.5': 0.9099047651737691, '0.7': 0.6181847283226215}
difference: {'0.3': -0.01236312920559246, '0.5': -0.033135216229522424, '0.7': -0.07803236798440005}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': -0.0216279591752489, '0.5': -0.04487155834762624, '0.7': -0.11632764000693177}
  upper: {'0.3': -0.0038189960517806295, '0.5': -0.022068417007413518, '0.7': -0.043809956146666995}
  share_positive: {'0.3': 0.0, '0.5': 0.0, '0.7': 0.0}
