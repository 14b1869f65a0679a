# V2X-ViT: dense BEV features, delay-aware positional encoding, heterogeneous multi-agent attention
# (vehicle / infrastructure projections) and multi-scale window attention.
# Lite (CPU) scale on the synthetic OPV2V-like dataset: `bm2cp simulate` writes it to data/opv2v-lite, where
# data.root defaults to (relative to the working directory); elsewhere: `bm2cp train lite-v2xvit data.root=PATH`.
base: base/lite.yaml
name: lite-v2xvit
model:
  name: v2xvit
