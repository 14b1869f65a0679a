# BM2CP at the CPU scale: overlays pointpillars_lite.yaml (grid 128 x 64 at 0.8 m, 32-channel pillars, stride-1
# backbone). Camera: 128 x 256 input images (data.image_size) -> stride-8 features 16 x 32, 48 LID depth bins.
# The camera Z cell spans the grid's z range (CameraSettings default). Two supervised terms the paper does not
# have (bm2cp.models.camera.depth_loss, bm2cp.models.fusion.filter_loss): trained by detection alone, the depth
# head collapsed to its first bin and the filter kept every camera-only cell.
scale: lite
camera:
  enabled: true
  num_bins: 48
  d_min: 2.0
  d_max: 50.0
  bin_mode: LID
  widths: [16, 48, 96]     # the trunk widened past the first stage (which costs the most at 64 x 128): 1.15x the
  blocks_per_stage: 1      # training step of [16, 32, 64] / head 32 (benchmarks/bench_train.py --variant)
  head_channels: 64
  depth_loss_weight: 1.0   # BEVDepth-style CE on the projected LiDAR bins (own, then nearby agents')
  depth_mode: all          # Table 3b: none | ego | all
  share_depth_with: all    # every agent lifts its images with depth from the others
modal:
  strategy: biased         # Table 3a: biased | equal | none
  num_heads: 4
  token_grid: [8, 16]      # LiDAR tokens of 8 x 8 cells
  filter_threshold: 0.5    # Eq. 5, hard at evaluation; training multiplies by the weight
  filter_loss_weight: 1.0  # class-balanced BCE of the filter weight on the GT footprint
preference:
  importance: learned             # f_cls: BM2CP's calibrated importance head (PreferenceSettings)
  importance_loss_weight: 1.0
  confidence_input: fused_alone   # only for importance: detection_head
  hybrid_threshold: 0.0
  lidar_threshold: 0.5
  camera_threshold: 0.5
  normal_threshold: 0.5
  no_hybrid_threshold: 0.5
collab:
  strategy: attention      # Table 3c: attention | max | concat
