# No Fusion: the ego's own LiDAR only (lower bound, nothing sent).
# Lite (CPU) scale on the synthetic OPV2V-like dataset: `bm2cp simulate` writes it to data/opv2v-lite, where
# data.root defaults to (relative to the working directory); elsewhere: `bm2cp train lite-no_fusion data.root=PATH`.
base: base/lite.yaml
name: lite-no_fusion
model:
  name: no_fusion
