a: /work/runs/dair48v3/results/where2comm-ms-dair.npz
b: experiments/results/dair48-ms/predictions/where2comm.npz
metadata_a: {checkpoint: /work/runs/dair48v3/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: where2comm, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false,
  sensors: 'ego=both,nearby=both', split: test}
metadata_b: {checkpoint: /work/runs/dair48v2/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: where2comm, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false,
  sensors: 'ego=both,nearby=both', split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9319600607231648, '0.5': 0.9088371033335547, '0.7': 0.5977236505412755}
ap_b: {'0.3': 0.9347844856889918, '0.5': 0.9099047651737691, '0.7': 0.6181847283226215}
difference: {'0.3': -0.0028244249658269105, '0.5': -0.00106766184021434, '0.7': -0.020461077781345982}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': -0.010301664991064243, '0.5': -0.008644280431223578, '0.7': -0.05607840876029951}
  upper: {'0.3': 0.0043241929836777835, '0.5': 0.0070269673767454025, '0.7': 0.007237896140588015}
  share_positive: {'0.3': 0.235, '0.5': 0.391, '0.7': 0.098}
