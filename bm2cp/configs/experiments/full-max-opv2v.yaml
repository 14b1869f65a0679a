# F-Cooper: dense BEV features, element-wise max fusion.
# Paper scale (BM2CP Sec. 4.1 and OpenCOOD's PointPillars setting) on OPV2V (CARLA + OpenCDA, up to 5 CAVs).
# data.root defaults to data/OPV2V under the working
# directory; elsewhere: `bm2cp train full-max-opv2v data.root=/path/to/OPV2V`. Multi-GPU:
# `torchrun --nproc_per_node=N -m bm2cp.cli train full-max-opv2v` (optim.batch_size is per GPU).
base: base/full-opv2v.yaml
name: full-max-opv2v
model:
  name: max
