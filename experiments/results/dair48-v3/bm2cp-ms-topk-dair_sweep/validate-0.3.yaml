checkpoint: /work/runs/dair48v3/bm2cp-ms-topk-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9024695340551581, '0.5': 0.8696199131088421, '0.7': 0.5448553614602073}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8752876786116212, '0.5': 0.8405850384235275, '0.7': 0.5206887790046708}
  upper: {'0.3': 0.9331610001962681, '0.5': 0.902107805378886, '0.7': 0.5748229288221895}
recall: {'0.3': 0.9211087420042644, '0.5': 0.8898365316275764, '0.7': 0.6673773987206824}
true_positives: {'0.3': 1296, '0.5': 1252, '0.7': 939}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1592
communication: {frames: 80, mean_elements: 4498.4, mean_bytes: 18874.675, log2_volume: 12.135196236653442, mean_nonzero: 2145.175,
  log2_l0: 11.066879629978402, mean_value_elements: 3502.4, log2_value_elements: 11.774128144293584}
