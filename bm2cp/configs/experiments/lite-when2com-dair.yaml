# When2com: request / match / select handshake, links pruned at a_j <= 0.2 at test.
# Lite (CPU) scale on the synthetic DAIR-V2X-C-like dataset: `bm2cp simulate --preset dair-lite` writes it to
# data/dair-lite, where data.root defaults to; elsewhere: `bm2cp train lite-when2com-dair data.root=PATH`.
base: base/lite-dair.yaml
name: lite-when2com-dair
model:
  name: when2com
