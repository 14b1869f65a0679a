# Late fusion: every agent detects alone, collaborators send boxes, the ego merges them by rotated NMS.
# Lite (CPU) scale on the synthetic OPV2V-like dataset: `bm2cp simulate` writes it to data/opv2v-lite, where
# data.root defaults to (relative to the working directory); elsewhere: `bm2cp train lite-late data.root=PATH`.
base: base/lite.yaml
name: lite-late
model:
  name: late
