checkpoint: /work/runs/dair48v3/bm2cp-ms-headimp-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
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
ap: {'0.3': 0.8527406159985127, '0.5': 0.8133727252791301, '0.7': 0.4934463439911032}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8144456294516135, '0.5': 0.7703229648337443, '0.7': 0.4484346553231486}
  upper: {'0.3': 0.8937662434592006, '0.5': 0.8605186693865171, '0.7': 0.5411583052940715}
recall: {'0.3': 0.8706467661691543, '0.5': 0.8343994314143568, '0.7': 0.6005685856432125}
true_positives: {'0.3': 1225, '0.5': 1174, '0.7': 845}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1525
communication: {frames: 80, mean_elements: 1902.5375, mean_bytes: 8176.575, log2_volume: 10.893709174938003, mean_nonzero: 507.5,
  log2_l0: 8.987264012072538, mean_value_elements: 985.2, log2_value_elements: 9.9442728176116}
