# BM2CP at the CPU scale: overlays pointpillars_lite.yaml (grid 128 x 64 at 0.8 m, 32-channel pillars, stride-1
# backbone). Camera: 128 x 256 input images (data.image_size) -> stride-8 features 16 x 32, 48 LID depth bins.
# The camera Z cell spans the grid's z range and there is no depth loss (CameraSettings defaults).
scale: lite
camera:
  enabled: true
  num_bins: 48
  d_min: 2.0
  d_max: 50.0
  bin_mode: LID
  widths: [16, 32, 64]
  blocks_per_stage: 1
  head_channels: 32
  depth_mode: all          # Table 3b: none | ego | all
  share_depth_with: all    # every agent lifts its images with depth from the others
modal:
  strategy: biased         # Table 3a: biased | equal | none
  num_heads: 4
  token_grid: [8, 16]      # LiDAR tokens of 8 x 8 cells
  filter_threshold: 0.5    # Eq. 5, hard at evaluation; training multiplies by the weight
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
