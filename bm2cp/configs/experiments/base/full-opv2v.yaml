# Settings every full-opv2v experiment shares: the paper's scale on OPV2V. Each experiment file names its
# method (`model.name`) and `base: base/full-opv2v.yaml`; its own keys replace these.
data:
  name: OPV2V
  train_split: train
  val_split: validate
  test_split: test
  cooperative:
    comm_range: 70.0
    max_agents: 5
    pc_range: [-140.8, -38.4, -3.0, 140.8, 38.4, 1.0]
    random_ego_in_training: true
  augment:
    flip_prob: 0.5
    rotation_deg: 45.0
    scale_range: [0.95, 1.05]
  image_size: [384, 512]   # H, W (800x600 cameras resized to 512x384, intrinsics rescaled)
  num_workers: 8
model:
  params:
    scale: full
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
