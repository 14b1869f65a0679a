# F-Cooper: element-wise max of the agents' pillar maps before the backbone.
# Lite (CPU) scale on the synthetic DAIR-V2X-C-like dataset: `bm2cp simulate --preset dair-lite` writes it to
# data/dair-lite, where data.root defaults to; elsewhere: `bm2cp train lite-max-dair data.root=PATH`.
base: base/lite-dair.yaml
name: lite-max-dair
model:
  name: max
