# Attention: per-cell multi-head attention over agents (OpenCOOD AttFusion).
# Lite (CPU) scale on the synthetic DAIR-V2X-C-like dataset: `bm2cp simulate --preset dair-lite` writes it to
# data/dair-lite, where data.root defaults to; elsewhere: `bm2cp train lite-attention-dair data.root=PATH`.
base: base/lite-dair.yaml
name: lite-attention-dair
model:
  name: attention
