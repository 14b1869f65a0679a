# When2com: request / match / select handshake (learned keys and queries), links pruned at a_j <= 0.2 at test,
# the ego's map the attention-weighted sum of the selected agents' maps.
# Paper scale (BM2CP Sec. 4.1 and OpenCOOD's PointPillars setting) on DAIR-V2X-C (one vehicle + one roadside unit).
# data.root defaults to data/DAIR-V2X-C under the working
# directory; elsewhere: `bm2cp train full-when2com-dair data.root=/path/to/DAIR-V2X-C`. Multi-GPU:
# `torchrun --nproc_per_node=N -m bm2cp.cli train full-when2com-dair` (optim.batch_size is per GPU).
base: base/full-dair.yaml
name: full-when2com-dair
model:
  name: when2com
