checkpoint: /work/runs/dair48t3/table3/bm2cp_depth_none/checkpoints/step-00001440/model.safetensors
model: bm2cp_depth_none
checkpoint_epoch: 6
checkpoint_step: 1440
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
ap: {'0.3': 0.8717575410293048, '0.5': 0.8337310418165846, '0.7': 0.43641973154986297}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8488297738208519, '0.5': 0.8085114405109004, '0.7': 0.39740225956514497}
  upper: {'0.3': 0.8951512168657256, '0.5': 0.8613526125809656, '0.7': 0.4776394592720958}
recall: {'0.3': 0.8970170454545454, '0.5': 0.86328125, '0.7': 0.5763494318181818}
true_positives: {'0.3': 2526, '0.5': 2431, '0.7': 1623}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3262
communication: {frames: 160, mean_elements: 18311.7, mean_bytes: 75466.4, log2_volume: 14.160478112122222, mean_nonzero: 10135.86875,
  log2_l0: 13.307182127713215, mean_value_elements: 17756.8, log2_value_elements: 14.11608399276377}
