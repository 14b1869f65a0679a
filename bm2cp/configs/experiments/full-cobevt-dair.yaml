# CoBEVT: dense BEV features, fused axial attention (3D local window + dilated grid) over agents x cells.
# Paper scale (BM2CP Sec. 4.1 and OpenCOOD's PointPillars setting) on DAIR-V2X-C (one vehicle + one roadside unit).
# data.root defaults to data/DAIR-V2X-C under the working
# directory; elsewhere: `bm2cp train full-cobevt-dair data.root=/path/to/DAIR-V2X-C`. Multi-GPU:
# `torchrun --nproc_per_node=N -m bm2cp.cli train full-cobevt-dair` (optim.batch_size is per GPU).
base: base/full-dair.yaml
name: full-cobevt-dair
model:
  name: cobevt
