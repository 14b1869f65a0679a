# Late fusion: each agent detects alone (the no_fusion detector), boxes merged in the ego frame by NMS.
# Lite (CPU) scale on the synthetic DAIR-V2X-C-like dataset: `bm2cp simulate --preset dair-lite` writes it to
# data/dair-lite, where data.root defaults to; elsewhere: `bm2cp train lite-late-dair data.root=PATH`.
base: base/lite-dair.yaml
name: lite-late-dair
model:
  name: late
