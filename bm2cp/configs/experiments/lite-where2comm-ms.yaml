# Where2comm, multi-scale: confidence-selected sparse level-0 cells, attention at every backbone level.
# The detector as the BM2CP / Where2comm releases build it (fusion.multiscale, bm2cp/models/multiscale.py):
# collaborators send their level-0 cells, the ego computes levels 1-2 from what it received (sender frame),
# warps and fuses each level, then the deblocks, the concat, a shrink header 96 -> 64 (two 3x3 stride-1 convs:
# the paper's Table 5 384 -> 256 at the lite widths, the head kept on the 0.8 m grid) and the 1x1 heads.
# lite-where2comm is the same method fused once, after the whole backbone, without a shrink header.
# Lite (CPU) scale on the synthetic OPV2V-like dataset (data/opv2v-lite).
base: base/lite.yaml
name: lite-where2comm-ms
model:
  name: where2comm
  params:
    fusion:
      multiscale: true
    backbone:
      shrink_channels: 64
