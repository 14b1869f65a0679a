# PointPillars at the field's scale (REFERENCES.md section 4), OPV2V range; DAIR-V2X: override grid.pc_range
# to [-100.8, -40, -3, 100.8, 40, 1] and head.anchor_size to [4.5, 2.0, 1.56].
scale: full
bn_momentum: 0.01
grid:
  pc_range: [-140.8, -38.4, -3.0, 140.8, 38.4, 1.0]   # 704 x 192 pillars
  voxel_size: [0.4, 0.4, 4.0]
pillars:
  channels: 64
  max_points: 32
  max_pillars_train: 32000
  max_pillars_test: 70000
  sample_train: first
backbone:
  layers: [3, 4, 5]
  strides: [2, 2, 2]
  filters: [64, 128, 256]
  upsample_strides: [1, 2, 4]
  upsample_filters: [128, 128, 128]
  shrink_channels: 256     # 384 -> 256, two 3x3 convs; head and fusion at stride 2 (0.8 m, 352 x 96)
  shrink_kernel: 3
  upsample: centred   # transposed convs centred on each stage cell (ResNetBEVBackbone); corner = OpenCOOD's
head:
  anchor_size: [3.9, 1.6, 1.56]
  anchor_z: -1.0
  anchor_yaws_deg: [0.0, 90.0]
  pos_iou: 0.6
  neg_iou: 0.45
  use_direction: true
  score_threshold: 0.2
  nms_iou: 0.15
  max_detections: 100
comm:
  threshold: 0.01
  smooth_kernel: 5
  smooth_sigma: 1.0
  random_topk_train: true
  confidence_input: fused_alone   # the head scores each agent's map fused alone (CollaborativeDetector)
fusion:
  attention_heads: 8
