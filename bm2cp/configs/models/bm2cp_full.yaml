# BM2CP at the paper's scale: overlays pointpillars_full.yaml (OPV2V range, 0.4 m pillars, 64 channels, ResNet
# [3, 4, 5] backbone, head at stride 2). Camera (BM2CP Sec. 3.2 and its release's LSS settings): stride-8 encoder trained from scratch,
# 48 LID bins over [2, 50] m (DAIR: num_bins 98, d_max 100); one camera Z cell over the grid's z range (the
# release's -10..10 m reaches past the detected volume). The depth CE and the camera filter's BCE are on, as at
# the lite scale (bm2cp_lite.yaml says why); the paper and its release train both through detection alone.
scale: full
camera:
  enabled: true
  num_bins: 48
  d_min: 2.0
  d_max: 50.0
  bin_mode: LID
  widths: [64, 96, 128]
  blocks_per_stage: 2
  head_channels: 128
  depth_loss_weight: 1.0
  depth_mode: all
  share_depth_with: all
modal:
  strategy: biased
  num_heads: 8
  token_grid: [8, 32]      # LiDAR tokens of 24 x 22 pillars
  filter_threshold: 0.5    # Eq. 5, hard at evaluation; training multiplies by the weight
  filter_loss_weight: 1.0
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
  strategy: attention
