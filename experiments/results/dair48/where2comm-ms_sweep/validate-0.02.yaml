checkpoint: /work/runs/dair48/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
model: where2comm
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
ap: {'0.3': 0.9163817280129076, '0.5': 0.8890625751601772, '0.7': 0.5936028341233486}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 8
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.8906339872607777, '0.5': 0.8599956229163419, '0.7': 0.5344825498380383}
  upper: {'0.3': 0.9456605568819528, '0.5': 0.9175210840738144, '0.7': 0.652511979374872}
recall: {'0.3': 0.9289267945984364, '0.5': 0.9040511727078892, '0.7': 0.6886993603411514}
true_positives: {'0.3': 1307, '0.5': 1272, '0.7': 969}
sort_order: global
num_frames: 80
num_gt: 1407
num_detections: 1538
communication: {frames: 80, mean_elements: 220617.7875, mean_bytes: 909212.7, log2_volume: 17.75118958859142, mean_nonzero: 112305.35,
  log2_l0: 16.77706713088967, mean_value_elements: 213932.4, log2_value_elements: 17.706795469232965}
