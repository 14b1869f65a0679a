# CoBEVT: fused axial (window + grid) attention over agents x cells.
# Lite (CPU) scale on the synthetic DAIR-V2X-C-like dataset: `bm2cp simulate --preset dair-lite` writes it to
# data/dair-lite, where data.root defaults to; elsewhere: `bm2cp train lite-cobevt-dair data.root=PATH`.
base: base/lite-dair.yaml
name: lite-cobevt-dair
model:
  name: cobevt
