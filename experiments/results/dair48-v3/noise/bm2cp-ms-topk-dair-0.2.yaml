checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features-multiscale/AttentionFusion
noise_xy_std: 0.2
noise_yaw_std_deg: 0.2
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9273616896216601, '0.5': 0.8885805717029707, '0.7': 0.5438376828050223}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9090888198291674, '0.5': 0.8649440677780009, '0.7': 0.5082436158805481}
  upper: {'0.3': 0.9457912627470837, '0.5': 0.9127950865402982, '0.7': 0.5789535017036718}
recall: {'0.3': 0.9389204545454546, '0.5': 0.9037642045454546, '0.7': 0.6676136363636364}
true_positives: {'0.3': 2644, '0.5': 2545, '0.7': 1880}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3215
communication: {frames: 160, mean_elements: 19376.03125, mean_bytes: 80233.625, log2_volume: 14.241985476499844, mean_nonzero: 10839.44375,
  log2_l0: 13.404003103057917, mean_value_elements: 17813.8, log2_value_elements: 14.12070768129971}
