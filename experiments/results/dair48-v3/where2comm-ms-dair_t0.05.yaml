checkpoint: /work/runs/dair48v3/where2comm-ms-dair/checkpoints/step-00002880/model.safetensors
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
ap: {'0.3': 0.9284083730261898, '0.5': 0.9026007011879855, '0.7': 0.5798775601328445}
ap_interval:
  method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
  level: 0.95
  replicates: 1000
  seed: 0
  unit: scene
  units: 16
  unit_source: stored
  undefined_replicates: 0
  lower: {'0.3': 0.9087480026414171, '0.5': 0.8828336053514002, '0.7': 0.5272390246177315}
  upper: {'0.3': 0.9486348561818364, '0.5': 0.9226495676992222, '0.7': 0.636234526131382}
recall: {'0.3': 0.9399857954545454, '0.5': 0.9154829545454546, '0.7': 0.6906960227272727}
true_positives: {'0.3': 2647, '0.5': 2578, '0.7': 1945}
sort_order: global
num_frames: 160
num_gt: 2816
num_detections: 3166
communication: {frames: 160, mean_elements: 30218.925, mean_bytes: 124538.6, log2_volume: 14.883164718915387, mean_nonzero: 15160.0375,
  log2_l0: 13.88798570172581, mean_value_elements: 29303.2, log2_value_elements: 14.838770599556934}
