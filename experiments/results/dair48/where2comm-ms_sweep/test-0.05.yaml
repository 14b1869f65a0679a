checkpoint: /work/runs/dair48/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9292572907744492, '0.5': 0.8999640639175182, '0.7': 0.607978029943774}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9113942323207553, '0.5': 0.879280678644478, '0.7': 0.5651775469409424}
  upper: {'0.3': 0.9474797959345956, '0.5': 0.9218227996461233, '0.7': 0.6602849616495616}
recall: {'0.3': 0.9399857954545454, '0.5': 0.9133522727272727, '0.7': 0.7098721590909091}
true_positives: {'0.3': 2647, '0.5': 2572, '0.7': 1999}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3142
communication: {frames: 160, mean_elements: 30853.55625, mean_bytes: 127154.05, log2_volume: 14.913149166770058, mean_nonzero: 14542.275,
  log2_l0: 13.827965362319722, mean_value_elements: 29918.6, log2_value_elements: 14.868755047411604}
