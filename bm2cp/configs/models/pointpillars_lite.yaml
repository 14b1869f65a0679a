# CPU scale (this package's lite grid): 0.8 m pillars, 128 x 64. The backbone keeps output stride 1 so the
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
distill:               # disconet's early-fusion teacher (DistillConfig; weight: its default, 1e4 / 256 per cell)
  teacher: ""          # the teacher's run folder or pretrained:<name>, set by the experiment; training only
fusion:
  attention_heads: 4
  fcooper_stage: pillars   # fcooper/max: max over pillar features before the backbone (F-Cooper VFF); backbone = OpenCOOD's
  multiscale: false        # true: fuse at every backbone stage, as the BM2CP / Where2comm releases (FusionConfig)
  multiscale_shortcut: false  # true (with multiscale): the releases' dense levels 1-2 from the unmasked map, counted
  when2com:            # When2com handshake (original mrms_when2com.yml; OpenCOOD-style dair_when2com.yaml)
    query_size: 32
    key_size: 128               # the field's 256 at 256 channels, narrowed with the lite map
    mlp_hidden: [128, 64]       # the field's [256, 128]
    encoder_channels: [64, 32, 32, 16, 16]   # the field's [512, 256, 256, 256, 256] ...
    encoder_strides: [1, 1, 2, 2, 2]         # ... at strides [1, 1, 2, 1, 2]: 16 x 8 x 16 = 2048 inputs per MLP
    prune_threshold: 0.2        # test-time link pruning (the original's activated_select)
  v2xvit:              # V2X-ViT (OpenCOOD point_pillar_v2xvit.yaml), 96 channels, cut to CPU cost: lite train step
                       # 4.7-4.8 s = 2.1-2.5x attention's (3 layers x [4, 8, 16] x 96: 14.9-22.9 s; bench_detector)
    depth: 1                    # the field's 3 layers, cut to CPU cost; one layer keeps HMSA + MSwin + FFN
    heads: 3                    # HMSA 3 x 32 (the field's 8 x 32 at 256 channels)
    dim_head: 32
    windows: [4, 16]            # the field's smallest and largest of [4, 8, 16] (3.2 m and 12.8 m); 64 x 128 divides
    window_heads: [3, 1]        # heads x size = 48 per branch, half the map's 96 channels (the field's 16 x 16 and
    window_dim_heads: [16, 48]  # 4 x 64 = 256, full width): the branch head sizes kept, half the heads
    ffn_ratio: 1.0
    dropout: 0.3
    dpe_ratio: 2.0              # sinusoid steps per frame of delay (OpenCOOD RTE_ratio)
  disconet:            # DiscoNet edge network 2C -> hidden -> 1 (1x1 convs)
    hidden: [48, 12, 3]   # the field's 128, 32, 8 x 96 / 256 channels
  v2vnet:              # V2VNet GNN (OpenCOOD point_pillar_v2vnet.yaml)
    rounds: 1          # the field's K = 2, cut to CPU cost: each agent still hears every other (all-to-all graph);
                       # lite train step 3.6-3.7 s = 1.6-1.8x attention's (K = 2: 7.8-12.0 s; bench_detector)
    kernel: 3
  cobevt:              # CoBEVT fused axial attention (OpenCOOD point_pillar_cobevt.yaml)
    depth: 1           # the field's 3 blocks, cut to CPU cost: 1 block of window + grid attention (whole map);
                       # lite train step 3.8-4.0 s = 1.7-2.0x attention's (depth 3: 9.7-10.0 s; bench_detector)
    window: 4          # P: H and W are zero-padded to multiples of P
    dim_head: 32       # heads = channels / 32: 3 at the lite 96 channels
    ffn_ratio: 1.0
    dropout: 0.1
    max_agents: 5
