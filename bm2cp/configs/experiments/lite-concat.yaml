# Dense BEV features, [ego, max of collaborators] concatenated and mixed by a 1x1 conv.
# Lite (CPU) scale on the synthetic OPV2V-like dataset: `bm2cp simulate` writes it to data/opv2v-lite, where
# data.root defaults to (relative to the working directory); elsewhere: `bm2cp train lite-concat data.root=PATH`.
base: base/lite.yaml
name: lite-concat
model:
  name: concat
