# CPU scale (interfaces.md "lite" grid): 0.8 m pillars, 128 x 64. The backbone keeps output stride 1 so the
# head and the collaborative fusion work on 0.8 m cells, like the full scale's stride-2 output of 0.4 m pillars.
scale: lite
bn_momentum: 0.1
grid:
  pc_range: [-51.2, -25.6, -3.0, 51.2, 25.6, 1.0]
  voxel_size: [0.8, 0.8, 4.0]
pillars:
  channels: 32
  max_points: 32
  max_pillars_train: 8192
  max_pillars_test: 8192
  sample_train: first
backbone:
  layers: [1, 2, 2]
  strides: [1, 2, 2]
  filters: [32, 64, 128]
  upsample_strides: [1, 2, 4]
  upsample_filters: [32, 32, 32]
  shrink_channels: null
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
  attention_heads: 4
