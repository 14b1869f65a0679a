# V2X-ViT: heterogeneous (vehicle / infrastructure) attention, multi-scale windows, delay encoding.
# Lite (CPU) scale on the synthetic DAIR-V2X-C-like dataset: `bm2cp simulate --preset dair-lite` writes it to
# data/dair-lite, where data.root defaults to; elsewhere: `bm2cp train lite-v2xvit-dair data.root=PATH`.
base: base/lite-dair.yaml
name: lite-v2xvit-dair
model:
  name: v2xvit
