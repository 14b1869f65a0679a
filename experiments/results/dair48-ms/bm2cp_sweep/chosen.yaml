key: model.params.preference.hybrid_threshold
value: 0.5
val_ap@0.5: 0.8742073514172087
test:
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
  iou_thresholds:
  - 0.3
  - 0.5
  - 0.7
  ap:
    '0.3': 0.9259735674584031
    '0.5': 0.9016554939706984
    '0.7': 0.5791639176026805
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
      '0.3': 0.9087540041847942
      '0.5': 0.8820334331549676
      '0.7': 0.5248967115122565
    upper:
      '0.3': 0.9436080500901602
      '0.5': 0.9222269872782587
      '0.7': 0.6372848113728764
  recall:
    '0.3': 0.9375
    '0.5': 0.9154829545454546
    '0.7': 0.6772017045454546
  true_positives:
    '0.3': 2640
    '0.5': 2578
    '0.7': 1907
  sort_order: global
  num_frames: 160
  num_gt: 2816
  num_detections: 3176
  communication:
    frames: 160
    mean_elements: 6209.35625
    mean_bytes: 25970.775
    log2_volume: 12.600227990616084
    mean_nonzero: 2552.6
    log2_l0: 11.317751765521528
    mean_value_elements: 5046.6
    log2_value_elements: 12.301096025967393
