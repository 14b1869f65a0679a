# V2X-ViT: dense BEV features, delay-aware positional encoding, heterogeneous multi-agent attention
# (vehicle / infrastructure projections) and multi-scale window attention.
# Paper scale (REFERENCES.md sections 4-5) on OPV2V (CARLA + OpenCDA, up to 5 CAVs).
# data.root defaults to data/OPV2V under the working
# directory; elsewhere: `bm2cp train full-v2xvit-opv2v data.root=/path/to/OPV2V`. Multi-GPU:
# `torchrun --nproc_per_node=N -m bm2cp.cli train full-v2xvit-opv2v` (optim.batch_size is per GPU).
name: full-v2xvit-opv2v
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
  name: v2xvit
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
