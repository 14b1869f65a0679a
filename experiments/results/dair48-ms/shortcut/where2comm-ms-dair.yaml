checkpoint: /work/runs/dair48v2/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9347842318462126, '0.5': 0.9099044136979508, '0.7': 0.6181844170633515}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9174731347681463, '0.5': 0.8892288345721789, '0.7': 0.5682381870813642}
  upper: {'0.3': 0.9523411913264977, '0.5': 0.9304888393985816, '0.7': 0.6775945881776547}
recall: {'0.3': 0.9417613636363636, '0.5': 0.9193892045454546, '0.7': 0.7180397727272727}
true_positives: {'0.3': 2652, '0.5': 2589, '0.7': 2022}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3094
communication: {frames: 160, mean_elements: 466586.15625, mean_bytes: 1899069.25, log2_volume: 18.83178397720307, mean_nonzero: 260121.66875,
  log2_l0: 17.98882705863143, mean_value_elements: 458405.0, log2_value_elements: 18.80626325464826}
