# Settings every full-dair experiment shares: the paper's scale on DAIR-V2X-C (one vehicle + one roadside unit). Each experiment file names its
# method (`model.name`) and `base: base/full-dair.yaml`; its own keys replace these.
data:
  name: DAIR-V2X-C
  train_split: train
  val_split: validate
  test_split: test
  cooperative:
    comm_range: 100.0
    max_agents: 2
    pc_range: [-100.8, -40.0, -3.0, 100.8, 40.0, 1.0]
    random_ego_in_training: true
  augment:
    flip_prob: 0.5
    rotation_deg: 45.0
    scale_range: [0.95, 1.05]
  image_size: [360, 480]   # H, W (1920x1080 cameras resized to 480x360, intrinsics rescaled)
  num_workers: 8
model:
  params:
    scale: full
    grid:
      pc_range: [-100.8, -40.0, -3.0, 100.8, 40.0, 1.0]   # 504 x 200 pillars
    head:
      anchor_size: [4.5, 2.0, 1.56]
optim:
  lr: 0.002
  weight_decay: 0.0001
  milestones: [15, 25]
  gamma: 0.1
  epochs: 30
  batch_size: 2
  grad_clip: 10.0
eval:
  iou_thresholds: [0.3, 0.5, 0.7]
  global_sort: true
run:
  seed: 0
  device: auto
  log_interval: 50
  val_interval: 1
  ckpt_interval: 2000
  best_metric: ap@0.7
