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
ap: {'0.3': 0.8897906584598745, '0.5': 0.8501959701997777, '0.7': 0.5205567243307705}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8708226632415432, '0.5': 0.8264580509145721, '0.7': 0.4819331532212197}
  upper: {'0.3': 0.9095477217912835, '0.5': 0.8764750350348222, '0.7': 0.5661442167114419}
recall: {'0.3': 0.9034090909090909, '0.5': 0.8678977272727273, '0.7': 0.6363636363636364}
true_positives: {'0.3': 2544, '0.5': 2444, '0.7': 1792}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3077
communication: {frames: 160, mean_elements: 1141.8, mean_bytes: 4705.6, log2_volume: 10.157094252107816, mean_nonzero: 434.9625,
  log2_l0: 8.76474721511285, mean_value_elements: 1107.2, log2_value_elements: 10.112700132749362}
