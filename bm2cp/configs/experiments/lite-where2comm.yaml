# Where2comm: confidence-selected sparse BEV cells, attention fusion.
# Lite (CPU) scale on the synthetic OPV2V-like dataset: `bm2cp simulate` writes it to data/opv2v-lite, where
# data.root defaults to (relative to the working directory); elsewhere: `bm2cp train lite-where2comm data.root=PATH`.
base: base/lite.yaml
name: lite-where2comm
model:
  name: where2comm
