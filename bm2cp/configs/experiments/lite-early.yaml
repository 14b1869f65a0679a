# Early fusion: collaborators send raw points; the ego detects on the merged cloud.
# Lite (CPU) scale on the synthetic OPV2V-like dataset: `bm2cp simulate` writes it to data/opv2v-lite, where
# data.root defaults to (relative to the working directory); elsewhere: `bm2cp train lite-early data.root=PATH`.
base: base/lite.yaml
name: lite-early
model:
  name: early
