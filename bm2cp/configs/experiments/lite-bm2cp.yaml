# BM2CP: LiDAR + camera, biased modal fusion, cooperative depth, preference-map communication, attention.
# Lite (CPU) scale on the synthetic OPV2V-like dataset: `bm2cp simulate` writes it to data/opv2v-lite, where
# data.root defaults to (relative to the working directory); elsewhere: `bm2cp train lite-bm2cp data.root=PATH`.
base: base/lite.yaml
name: lite-bm2cp
model:
  name: bm2cp
