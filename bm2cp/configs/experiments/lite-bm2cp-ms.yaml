# BM2CP, multi-scale: LiDAR + camera, biased modal fusion, cooperative depth, preference-map level-0 cells,
# attention at every backbone level.
# The detector as the BM2CP / Where2comm releases build it (fusion.multiscale, bm2cp/models/multiscale.py):
# collaborators send their level-0 cells, the ego computes levels 1-2 from what it received (sender frame),
# warps and fuses each level, then the deblocks, the concat, a shrink header 96 -> 64 (two 3x3 stride-1 convs:
# the paper's Table 5 384 -> 256 at the lite widths, the head kept on the 0.8 m grid) and the 1x1 heads.
# lite-bm2cp is the same method fused once, after the whole backbone, without a shrink header.
# Lite (CPU) scale on the synthetic OPV2V-like dataset (data/opv2v-lite).
base: base/lite.yaml
name: lite-bm2cp-ms
model:
  name: bm2cp
  params:
    fusion:
      multiscale: true
    backbone:
      shrink_channels: 64
    preference:
      # Where2comm's random top-K of the importance in training, the preference mask at evaluation (our
      # choice, bm2cp/models/comm/preference.py; measured against the mask in experiments/results/dair48-v3)
      train_selection: random_topk
