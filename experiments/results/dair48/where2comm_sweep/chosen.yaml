key: model.params.comm.threshold
value: 0.07
val_ap@0.5: 0.8588026017150313
test:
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
  iou_thresholds:
  - 0.3
  - 0.5
  - 0.7
  ap:
    '0.3': 0.9279053099679269
    '0.5': 0.8933084779092737
    '0.7': 0.4864425249075953
  ap_interval:
    method: percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement
    level: 0.95
    replicates: 1000
    seed: 0
    unit: scene
    units: 16
    unit_source: stored
    undefined_replicates: 0
    lower:
      '0.3': 0.9051492237585081
      '0.5': 0.866620039567395
      '0.7': 0.4374837257282204
    upper:
      '0.3': 0.9501790389553061
      '0.5': 0.9186937880052499
      '0.7': 0.5376689347181968
  recall:
    '0.3': 0.9399857954545454
    '0.5': 0.9076704545454546
    '0.7': 0.6161221590909091
  true_positives:
    '0.3': 2647
    '0.5': 2556
    '0.7': 1735
  sort_order: global
  num_frames: 160
  num_gt: 2816
  num_detections: 3280
  communication:
    frames: 160
    mean_elements: 30972.1
    mean_bytes: 125165.6
    log2_volume: 14.918681584869859
    mean_nonzero: 13296.8625
    log2_l0: 13.698798250112356
    mean_value_elements: 30652.8
    log2_value_elements: 14.903731243403888
