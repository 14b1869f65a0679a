a: experiments/results/dair48-ms/predictions/where2comm.npz
b: /work/main/experiments/results/dair48/predictions/where2comm-ms.npz
metadata_a: {checkpoint: /work/runs/dair48v2/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: where2comm, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false,
  sensors: 'ego=both,nearby=both', split: test}
metadata_b: {checkpoint: /work/runs/dair48/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors, checkpoint_epoch: 12,
  checkpoint_step: 2880, collaboration: features-multiscale/AttentionFusion, comm_range: 100.0, dataset: /work/data/dair-lite-48,
  max_agents: 2, max_cameras: null, model: where2comm, noise_xy_std: 0.0, noise_yaw_std_deg: 0.0, pose_correction: false,
  sensors: 'ego=both,nearby=both', split: test}
iou_thresholds: [0.3, 0.5, 0.7]
sort_order: global
num_frames: 160
num_gt: 2816
ap_a: {'0.3': 0.9347844856889918, '0.5': 0.9099047651737691, '0.7': 0.6181847283226215}
ap_b: {'0.3': 0.9341219878282969, '0.5': 0.9085075457113452, '0.7': 0.6159741563293477}
difference: {'0.3': 0.0006624978606948329, '0.5': 0.001397219462423882, '0.7': 0.002210571993273791}
difference_interval:
  method: paired percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement, the same units for both
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': -0.0016373437525698685, '0.5': -0.0006832321750744437, '0.7': -0.006423448006020074}
  upper: {'0.3': 0.0030733376285429132, '0.5': 0.0038704792941765204, '0.7': 0.00967359197781956}
  share_positive: {'0.3': 0.724, '0.5': 0.889, '0.7': 0.697}
