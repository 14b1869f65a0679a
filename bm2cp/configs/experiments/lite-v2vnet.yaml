# V2VNet: dense BEV features, K = 2 rounds of masked mean messages and ConvGRU updates (fusion.v2vnet).
# Lite (CPU) scale on the synthetic OPV2V-like dataset: `bm2cp simulate` writes it to data/opv2v-lite, where
# data.root defaults to (relative to the working directory); elsewhere: `bm2cp train lite-v2vnet data.root=PATH`.
base: base/lite.yaml
name: lite-v2vnet
model:
  name: v2vnet
