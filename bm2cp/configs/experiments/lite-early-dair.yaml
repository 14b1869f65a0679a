# Early fusion: raw points of every agent merged in the ego frame (also DiscoNet's teacher).
# Lite (CPU) scale on the synthetic DAIR-V2X-C-like dataset: `bm2cp simulate --preset dair-lite` writes it to
# data/dair-lite, where data.root defaults to; elsewhere: `bm2cp train lite-early-dair data.root=PATH`.
base: base/lite-dair.yaml
name: lite-early-dair
model:
  name: early
