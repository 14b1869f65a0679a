checkpoint: /work/runs/dair48/where2comm-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/dair-lite-48
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=both
max_agents: 2
max_cameras: null
comm_range: 100.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9276041077604702, '0.5': 0.8939348391259765, '0.7': 0.48675331205316325}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9047299840820913, '0.5': 0.867463071003351, '0.7': 0.4371217881926347}
  upper: {'0.3': 0.9499167333203623, '0.5': 0.9188051139985273, '0.7': 0.5381737855469337}
recall: {'0.3': 0.9392755681818182, '0.5': 0.9080255681818182, '0.7': 0.6161221590909091}
true_positives: {'0.3': 2645, '0.5': 2557, '0.7': 1735}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3260
communication: {frames: 160, mean_elements: 60210.325, mean_bytes: 243324.2, log2_volume: 15.877723284292559, mean_nonzero: 29691.275,
  log2_l0: 14.85775142628197, mean_value_elements: 59589.6, log2_value_elements: 15.862772942826586}
