key:
- model.params.preference.hybrid_threshold
- model.params.preference.lidar_threshold
- model.params.preference.camera_threshold
- model.params.preference.normal_threshold
- model.params.preference.no_hybrid_threshold
value: 0.5
val_ap@0.5: 0.7596578294829723
test:
  checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
  model: bm2cp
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
    '0.3': 0.8887977314787917
    '0.5': 0.7890478175270436
    '0.7': 0.3918161554060935
  recall:
    '0.3': 0.9211484027496967
    '0.5': 0.8362312980186009
    '0.7': 0.5086938940558027
  true_positives:
    '0.3': 2278
    '0.5': 2068
    '0.7': 1258
  sort_order: global
  num_frames: 160
  num_gt: 2473
  num_detections: 2797
  communication:
    frames: 160
    mean_elements: 21006.11875
    mean_bytes: 87507.9375
    log2_volume: 14.358522002893347
    mean_nonzero: 6506.3375
    log2_l0: 12.667629945182458
    mean_value_elements: 15143.4
    log2_value_elements: 13.886401535496844
