checkpoint: /work/runs/dair48/bm2cp-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=camera,nearby=lidar
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.1829338915389867, '0.5': 0.14378369071296132, '0.7': 0.026873571204250508}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.12751288415981377, '0.5': 0.0989006969663298, '0.7': 0.01355249058211052}
  upper: {'0.3': 0.23268950145003173, '0.5': 0.1853629365180312, '0.7': 0.043275035837313534}
recall: {'0.3': 0.2705965909090909, '0.5': 0.22478693181818182, '0.7': 0.07990056818181818}
true_positives: {'0.3': 762, '0.5': 633, '0.7': 225}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 1677
communication: {frames: 160, mean_elements: 10632.16875, mean_bytes: 43156.40625, log2_volume: 13.37614828740034, mean_nonzero: 4219.14375,
  log2_l0: 12.04273452696672, mean_value_elements: 10114.2, log2_value_elements: 13.304094591519151}
