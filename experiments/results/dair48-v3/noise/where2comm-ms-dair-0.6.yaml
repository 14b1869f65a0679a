checkpoint: /work/runs/dair48v3/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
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
ap: {'0.3': 0.8832925334281028, '0.5': 0.7951202719634256, '0.7': 0.386550859459876}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8669513927099336, '0.5': 0.7698468386352779, '0.7': 0.3432351324634418}
  upper: {'0.3': 0.8981504559542244, '0.5': 0.8185289026464487, '0.7': 0.43421156054234117}
recall: {'0.3': 0.9030539772727273, '0.5': 0.8341619318181818, '0.7': 0.5475852272727273}
true_positives: {'0.3': 2543, '0.5': 2349, '0.7': 1542}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3089
communication: {frames: 160, mean_elements: 270051.58125, mean_bytes: 1112939.85, log2_volume: 18.042875470254412, mean_nonzero: 160871.325,
  log2_l0: 17.295547665836423, mean_value_elements: 261868.2, log2_value_elements: 17.998481350895958}
