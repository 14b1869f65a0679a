# No Fusion: the ego's own LiDAR only (lower bound, nothing sent).
# Paper scale (BM2CP Sec. 4.1 and OpenCOOD's PointPillars setting) on OPV2V (CARLA + OpenCDA, up to 5 CAVs).
# data.root defaults to data/OPV2V under the working
# directory; elsewhere: `bm2cp train full-no_fusion-opv2v data.root=/path/to/OPV2V`. Multi-GPU:
# `torchrun --nproc_per_node=N -m bm2cp.cli train full-no_fusion-opv2v` (optim.batch_size is per GPU).
base: base/full-opv2v.yaml
name: full-no_fusion-opv2v
model:
  name: no_fusion
