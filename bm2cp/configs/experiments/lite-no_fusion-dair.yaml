# No fusion: the ego's own LiDAR only.
# Lite (CPU) scale on the synthetic DAIR-V2X-C-like dataset: `bm2cp simulate --preset dair-lite` writes it to
# data/dair-lite, where data.root defaults to; elsewhere: `bm2cp train lite-no_fusion-dair data.root=PATH`.
base: base/lite-dair.yaml
name: lite-no_fusion-dair
model:
  name: no_fusion
