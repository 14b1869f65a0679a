key: model.params.fusion.attention_temperature
value: 1.0
val_ap@0.5: 0.7848132234896681
test:
  checkpoint: /work/runs/lite12/attention/checkpoints/step-00002880/model.safetensors
  model: attention
  checkpoint_epoch: 12
  checkpoint_step: 2880
  dataset: /work/data/opv2v-lite
  split: test
  collaboration: features/AttentionFusion
  noise_xy_std: 0.0
  noise_yaw_std_deg: 0.0
  sensors: ego=both,nearby=both
  max_agents: 5
  max_cameras: null
  comm_range: 70.0
  pose_correction: false
  iou_thresholds:
  - 0.3
  - 0.5
  - 0.7
  ap:
    '0.3': 0.9080570075174956
    '0.5': 0.809030264111082
    '0.7': 0.3952562538647152
  recall:
    '0.3': 0.9377274565305297
    '0.5': 0.8564496562879094
    '0.7': 0.5220380105135463
  true_positives:
    '0.3': 2319
    '0.5': 2118
    '0.7': 1291
  sort_order: global
  num_frames: 160
  num_gt: 2473
  num_detections: 2806
  communication:
    frames: 160
    mean_elements: 1572864.0
    mean_bytes: 6291456.0
    log2_volume: 20.584962500721158
    mean_nonzero: 1048078.90625
    log2_l0: 19.99931590582763
    mean_value_elements: 1572864.0
    log2_value_elements: 20.584962500721158
