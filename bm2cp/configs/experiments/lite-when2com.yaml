# When2com: request / match / select handshake (learned keys and queries), links pruned at a_j <= 0.2 at test,
# the ego's map the attention-weighted sum of the selected agents' maps.
# Lite (CPU) scale on the synthetic OPV2V-like dataset: `bm2cp simulate` writes it to data/opv2v-lite, where
# data.root defaults to (relative to the working directory); elsewhere: `bm2cp train lite-when2com data.root=PATH`.
base: base/lite.yaml
name: lite-when2com
model:
  name: when2com
