checkpoint: /work/runs/dair48v2/bm2cp-ms-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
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
ap: {'0.3': 0.923457481372194, '0.5': 0.9001366400716274, '0.7': 0.573577087881008}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.906650038860253, '0.5': 0.8807633118069177, '0.7': 0.5249163981390081}
  upper: {'0.3': 0.9421807715144899, '0.5': 0.9214072007879739, '0.7': 0.6254538946803153}
recall: {'0.3': 0.9343039772727273, '0.5': 0.9129971590909091, '0.7': 0.6782670454545454}
true_positives: {'0.3': 2631, '0.5': 2571, '0.7': 1910}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3124
communication: {frames: 160, mean_elements: 217655.6, mean_bytes: 873554.325, log2_volume: 17.73168761373697, mean_nonzero: 123070.61875,
  log2_l0: 16.909126855730857, mean_value_elements: 216043.2, log2_value_elements: 17.72096029698368}
