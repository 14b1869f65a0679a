# Where2comm: BEV cells above a confidence threshold, per-cell attention.
# Lite (CPU) scale on the synthetic DAIR-V2X-C-like dataset: `bm2cp simulate --preset dair-lite` writes it to
# data/dair-lite, where data.root defaults to; elsewhere: `bm2cp train lite-where2comm-dair data.root=PATH`.
base: base/lite-dair.yaml
name: lite-where2comm-dair
model:
  name: where2comm
