# CoBEVT: dense BEV features, fused axial attention (3D local window + dilated grid) over agents x cells.
# Lite (CPU) scale on the synthetic OPV2V-like dataset: `bm2cp simulate` writes it to data/opv2v-lite, where
# data.root defaults to (relative to the working directory); elsewhere: `bm2cp train lite-cobevt data.root=PATH`.
base: base/lite.yaml
name: lite-cobevt
model:
  name: cobevt
