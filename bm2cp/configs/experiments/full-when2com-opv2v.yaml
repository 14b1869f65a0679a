# When2com: request / match / select handshake (learned keys and queries), links pruned at a_j <= 0.2 at test,
# the ego's map the attention-weighted sum of the selected agents' maps.
# Paper scale (BM2CP Sec. 4.1 and OpenCOOD's PointPillars setting) on OPV2V (CARLA + OpenCDA, up to 5 CAVs).
# data.root defaults to data/OPV2V under the working
# directory; elsewhere: `bm2cp train full-when2com-opv2v data.root=/path/to/OPV2V`. Multi-GPU:
# `torchrun --nproc_per_node=N -m bm2cp.cli train full-when2com-opv2v` (optim.batch_size is per GPU).
base: base/full-opv2v.yaml
name: full-when2com-opv2v
model:
  name: when2com
