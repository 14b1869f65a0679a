# F-Cooper: dense BEV features, element-wise max fusion.
# Paper scale (BM2CP Sec. 4.1 and OpenCOOD's PointPillars setting) on DAIR-V2X-C (one vehicle + one roadside unit).
# data.root defaults to data/DAIR-V2X-C under the working
# directory; elsewhere: `bm2cp train full-max-dair data.root=/path/to/DAIR-V2X-C`. Multi-GPU:
# `torchrun --nproc_per_node=N -m bm2cp.cli train full-max-dair` (optim.batch_size is per GPU).
base: base/full-dair.yaml
name: full-max-dair
model:
  name: max
