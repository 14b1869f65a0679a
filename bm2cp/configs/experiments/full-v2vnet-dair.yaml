# V2VNet: dense BEV features, K = 2 rounds of masked mean messages and ConvGRU updates (fusion.v2vnet).
# Paper scale (BM2CP Sec. 4.1 and OpenCOOD's PointPillars setting) on DAIR-V2X-C (one vehicle + one roadside unit).
# data.root defaults to data/DAIR-V2X-C under the working
# directory; elsewhere: `bm2cp train full-v2vnet-dair data.root=/path/to/DAIR-V2X-C`. Multi-GPU:
# `torchrun --nproc_per_node=N -m bm2cp.cli train full-v2vnet-dair` (optim.batch_size is per GPU).
base: base/full-dair.yaml
name: full-v2vnet-dair
model:
  name: v2vnet
