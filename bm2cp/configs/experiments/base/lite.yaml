# Settings every lite experiment shares: the lite (CPU) scale on the synthetic OPV2V-like data (`bm2cp simulate --preset opv2v-lite`). Each experiment file names its
# method (`model.name`) and `base: base/lite.yaml`; its own keys replace these.
data:
  name: opv2v-lite
  train_split: train
  val_split: validate
  test_split: test
  cooperative:
    comm_range: 70.0
    max_agents: 5
    pc_range: [-51.2, -25.6, -3.0, 51.2, 25.6, 1.0]
    random_ego_in_training: true
  augment:
    flip_prob: 0.5
    rotation_deg: 45.0
    scale_range: [0.95, 1.05]
  image_size: [128, 256]   # H, W of camera inputs (used by camera models; LiDAR models do not read images)
  # The 256x192 opv2v-lite images keep their scale (fx = fy = 107.4; resizing to 128x256 squashed fy to 72)
  # and lose their top 64 rows: rows 64-191 hold 99.6 % of the pixels on GT objects within 50 m and the
  # horizon (row 96 -> 32), measured on a simulated validate split.
  resize_size: [192, 256]
  num_workers: 1
model:
  params:
    scale: lite
optim:
  lr: 0.002
  weight_decay: 0.0001
  schedule: cosine         # warm-up + cosine: converges within the fixed CPU budget
  warmup_epochs: 0.5
  epochs: 12         # no_fusion reaches its validation plateau at about 12 (the 6-epoch table was short of it)
  batch_size: 2
  grad_clip: 10.0
eval:
  iou_thresholds: [0.3, 0.5, 0.7]
  global_sort: true
run:
  seed: 0
  device: auto
  log_interval: 10
  val_interval: 3
  ckpt_interval: 200
  best_metric: ap@0.5
