# BM2CP: LiDAR + camera, biased modal fusion, cooperative depth, preference-map communication, attention.
# Lite (CPU) scale on the synthetic DAIR-V2X-C-like dataset: `bm2cp simulate --preset dair-lite` writes it to
# data/dair-lite, where data.root defaults to; elsewhere: `bm2cp train lite-bm2cp-dair data.root=PATH`.
base: base/lite-dair.yaml
name: lite-bm2cp-dair
model:
  name: bm2cp
