# V2VNet: neighbour messages, mean aggregation and a ConvGRU.
# Lite (CPU) scale on the synthetic DAIR-V2X-C-like dataset: `bm2cp simulate --preset dair-lite` writes it to
# data/dair-lite, where data.root defaults to; elsewhere: `bm2cp train lite-v2vnet-dair data.root=PATH`.
base: base/lite-dair.yaml
name: lite-v2vnet-dair
model:
  name: v2vnet
