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
ap: {'0.3': 0.9077286467191712, '0.5': 0.8765878187871362, '0.7': 0.5491759047040146}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8893484904955516, '0.5': 0.8562036800211236, '0.7': 0.5047889326242553}
  upper: {'0.3': 0.9263585988221005, '0.5': 0.8986188161839075, '0.7': 0.5988827918592062}
recall: {'0.3': 0.9200994318181818, '0.5': 0.8916903409090909, '0.7': 0.6605113636363636}
true_positives: {'0.3': 2591, '0.5': 2511, '0.7': 1860}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3166
communication: {frames: 160, mean_elements: 3014.34375, mean_bytes: 12422.75, log2_volume: 11.557628233164506, mean_nonzero: 1190.3125,
  log2_l0: 10.217124667450703, mean_value_elements: 2923.0, log2_value_elements: 11.513234113806053}
