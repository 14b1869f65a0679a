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
ap: {'0.3': 0.9347844856889918, '0.5': 0.9099047651737691, '0.7': 0.6181847283226215}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9174737439663017, '0.5': 0.8892295403484678, '0.7': 0.5682406838496861}
  upper: {'0.3': 0.9523422521962759, '0.5': 0.930489363340833, '0.7': 0.6775948556384802}
recall: {'0.3': 0.9417613636363636, '0.5': 0.9193892045454546, '0.7': 0.7180397727272727}
true_positives: {'0.3': 2652, '0.5': 2589, '0.7': 2022}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3094
communication: {frames: 160, mean_elements: 269978.15625, mean_bytes: 1112637.25, log2_volume: 18.042483158954962, mean_nonzero: 139264.90625,
  log2_l0: 17.087472229449205, mean_value_elements: 261797.0, log2_value_elements: 17.998089039596508}
