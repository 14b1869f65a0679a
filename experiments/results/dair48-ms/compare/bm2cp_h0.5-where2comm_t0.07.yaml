a: experiments/results/dair48-ms/predictions/bm2cp_h0.5.npz
b: experiments/results/dair48-ms/predictions/where2comm_t0.07.npz
metadata_a: {checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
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
ap_a: {'0.3': 0.9259735674584031, '0.5': 0.9016554939706984, '0.7': 0.5791639176026805}
ap_b: {'0.3': 0.9289944482660849, '0.5': 0.9006135404169378, '0.7': 0.6127146341912348}
difference: {'0.3': -0.003020880807681814, '0.5': 0.0010419535537606883, '0.7': -0.03355071658855435}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': -0.009417073264975118, '0.5': -0.00962431347679413, '0.7': -0.08047741546328226}
  upper: {'0.3': 0.005332184625494431, '0.5': 0.011812465893426579, '0.7': 0.0033637850157557676}
  share_positive: {'0.3': 0.21, '0.5': 0.591, '0.7': 0.038}
