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
ap: {'0.3': 0.9252829111070059, '0.5': 0.9009710306530563, '0.7': 0.5758992649459477}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9076850299051445, '0.5': 0.8805405869065439, '0.7': 0.5209704018043148}
  upper: {'0.3': 0.9439583645924245, '0.5': 0.9227767762614126, '0.7': 0.6314317784546611}
recall: {'0.3': 0.9364346590909091, '0.5': 0.9137073863636364, '0.7': 0.6779119318181818}
true_positives: {'0.3': 2637, '0.5': 2573, '0.7': 1909}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3165
communication: {frames: 160, mean_elements: 10793.88125, mean_bytes: 44864.575, log2_volume: 13.397926100101367, mean_nonzero: 5086.3625,
  log2_l0: 12.312418569795858, mean_value_elements: 9492.2, log2_value_elements: 13.212526782999301}
