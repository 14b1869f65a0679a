# DiscoNet: dense BEV features, per-cell edge weights softmaxed over agents (fusion.disconet), distilled from a
# frozen early-fusion teacher (model.params.distill). Two stages, the teacher first:
#   bm2cp train full-early-opv2v --out runs/full-early-opv2v
#   bm2cp train full-disconet-opv2v model.params.distill.teacher=runs/full-early-opv2v --out runs/full-disconet-opv2v
# Paper scale (BM2CP Sec. 4.1 and OpenCOOD's PointPillars setting) on OPV2V (CARLA + OpenCDA, up to 5 CAVs).
# data.root defaults to data/OPV2V under the working
# directory; elsewhere: `bm2cp train full-disconet-opv2v data.root=/path/to/OPV2V`. Multi-GPU:
# `torchrun --nproc_per_node=N -m bm2cp.cli train full-disconet-opv2v` (optim.batch_size is per GPU).
base: base/full-opv2v.yaml
name: full-disconet-opv2v
model:
  name: disconet
  params:
    distill: {teacher: runs/full-early-opv2v}
