checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.6
noise_yaw_std_deg: 0.6
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9006136620025845, '0.5': 0.8326161016235024, '0.7': 0.43242591115860607}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8846338027412983, '0.5': 0.8095612483383836, '0.7': 0.3926845259753692}
  upper: {'0.3': 0.9176569660482439, '0.5': 0.8560289445125427, '0.7': 0.46922159475165176}
recall: {'0.3': 0.91796875, '0.5': 0.8590198863636364, '0.7': 0.5813210227272727}
true_positives: {'0.3': 2585, '0.5': 2419, '0.7': 1637}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3222
communication: {frames: 160, mean_elements: 19377.28125, mean_bytes: 80239.25, log2_volume: 14.242078545643379, mean_nonzero: 10838.35,
  log2_l0: 13.403857521111663, mean_value_elements: 17813.8, log2_value_elements: 14.12070768129971}
