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
ap: {'0.3': 0.9064478626908998, '0.5': 0.8739582085561595, '0.7': 0.5574319227843916}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.88747520170968, '0.5': 0.8539863184675721, '0.7': 0.5127031102659315}
  upper: {'0.3': 0.925338208700125, '0.5': 0.8956482677177172, '0.7': 0.6089559061365034}
recall: {'0.3': 0.9193892045454546, '0.5': 0.8895596590909091, '0.7': 0.6633522727272727}
true_positives: {'0.3': 2589, '0.5': 2505, '0.7': 1868}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3133
communication: {frames: 160, mean_elements: 3078.69375, mean_bytes: 12687.95, log2_volume: 11.588102648527242, mean_nonzero: 1215.45625,
  log2_l0: 10.247282249568029, mean_value_elements: 2985.4, log2_value_elements: 11.54370852916879}
