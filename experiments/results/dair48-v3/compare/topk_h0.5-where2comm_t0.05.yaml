a: /work/runs/dair48v3/results/bm2cp-ms-topk-dair_h0.5.npz
b: /work/runs/dair48v3/results/where2comm-ms-dair_t0.05.npz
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
ap_a: {'0.3': 0.9295019409233168, '0.5': 0.891095121020854, '0.7': 0.5711573402975836}
ap_b: {'0.3': 0.9284083730261898, '0.5': 0.9026007011879855, '0.7': 0.5798775601328445}
difference: {'0.3': 0.0010935678971270013, '0.5': -0.011505580167131546, '0.7': -0.008720219835260945}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': -0.008774085176375545, '0.5': -0.025803857320796215, '0.7': -0.03700429482270633}
  upper: {'0.3': 0.012362745768108184, '0.5': 0.002365977685375035, '0.7': 0.02256439337820334}
  share_positive: {'0.3': 0.584, '0.5': 0.07, '0.7': 0.299}
