# Dense BEV features, per-cell multi-head attention across agents (OpenCOOD AttFusion).
# Lite (CPU) scale on the synthetic OPV2V-like dataset: `bm2cp simulate` writes it to data/opv2v-lite, where
# data.root defaults to (relative to the working directory); elsewhere: `bm2cp train lite-attention data.root=PATH`.
base: base/lite.yaml
name: lite-attention
model:
  name: attention
