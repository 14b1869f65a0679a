# Concat: ego || max(collaborators), 1x1 conv.
# Lite (CPU) scale on the synthetic DAIR-V2X-C-like dataset: `bm2cp simulate --preset dair-lite` writes it to
# data/dair-lite, where data.root defaults to; elsewhere: `bm2cp train lite-concat-dair data.root=PATH`.
base: base/lite-dair.yaml
name: lite-concat-dair
model:
  name: concat
