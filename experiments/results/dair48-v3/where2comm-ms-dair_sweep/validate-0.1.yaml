checkpoint: /work/runs/dair48v3/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: validate
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8940263057480722, '0.5': 0.8637432479456785, '0.7': 0.5471053036579023}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8605896412122278, '0.5': 0.8237327352308542, '0.7': 0.48745389285675117}
  upper: {'0.3': 0.935169170317015, '0.5': 0.9086281389238628, '0.7': 0.5992528168711335}
recall: {'0.3': 0.9118692253020612, '0.5': 0.8827292110874201, '0.7': 0.6574271499644634}
true_positives: {'0.3': 1283, '0.5': 1242, '0.7': 925}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1610
communication: {frames: 80, mean_elements: 6379.725, mean_bytes: 26292.2, log2_volume: 12.639278522180923, mean_nonzero: 2625.3875,
  log2_l0: 11.358314660991175, mean_value_elements: 6186.4, log2_value_elements: 12.594884402822471}
