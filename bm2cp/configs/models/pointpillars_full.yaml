# PointPillars at the field's scale (Lang et al., CVPR 2019, with OpenCOOD's OPV2V settings), OPV2V range; DAIR-V2X: override grid.pc_range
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
distill:               # disconet's early-fusion teacher (DistillConfig; weight: its default, 1e4 / 256 per cell)
  teacher: ""          # run folder of the teacher (bm2cp train full-early-<dataset> ...), set by the experiment; training only
fusion:
  attention_heads: 8
  fcooper_stage: pillars   # fcooper/max: max over pillar features before the backbone (F-Cooper VFF); backbone = OpenCOOD's
  multiscale: false        # true: fuse at every backbone stage, as the BM2CP / Where2comm releases (FusionConfig)
  multiscale_shortcut: false  # true (with multiscale): the releases' dense levels 1-2 from the unmasked map, counted
  when2com:            # When2com handshake (original mrms_when2com.yml; OpenCOOD-style dair_when2com.yaml)
    query_size: 32
    key_size: 256
    mlp_hidden: [256, 128]
    encoder_channels: [512, 256, 256, 256, 256]
    encoder_strides: [1, 1, 2, 1, 2]   # 256 x 24 x 88 inputs per MLP on OPV2V (138 M weights each; the field's)
    prune_threshold: 0.2        # test-time link pruning (the original's activated_select)
  v2xvit:              # V2X-ViT (OpenCOOD point_pillar_v2xvit.yaml)
    depth: 3
    heads: 8
    dim_head: 32
    windows: [4, 8, 16]
    window_heads: [16, 8, 4]
    window_dim_heads: [16, 32, 64]
    ffn_ratio: 1.0
    dropout: 0.3
    dpe_ratio: 2.0              # sinusoid steps per frame of delay (OpenCOOD RTE_ratio)
  disconet:            # DiscoNet edge network 2C -> hidden -> 1 (1x1 convs)
    hidden: [128, 32, 8]   # the field's ([BM] PixelWeightLayer)
  v2vnet:              # V2VNet GNN (OpenCOOD point_pillar_v2vnet.yaml)
    rounds: 2
    kernel: 3
  cobevt:              # CoBEVT fused axial attention (OpenCOOD point_pillar_cobevt.yaml)
    depth: 3
    window: 4          # P: H and W are zero-padded to multiples of P
    dim_head: 32       # heads = channels / 32: 8 at 256 channels
    ffn_ratio: 1.0
    dropout: 0.1
    max_agents: 5
