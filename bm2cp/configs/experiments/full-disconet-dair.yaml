# DiscoNet: dense BEV features, per-cell edge weights softmaxed over agents (fusion.disconet), distilled from a
# frozen early-fusion teacher (model.params.distill). Two stages, the teacher first:
#   bm2cp train full-early-dair --out runs/full-early-dair
#   bm2cp train full-disconet-dair model.params.distill.teacher=runs/full-early-dair --out runs/full-disconet-dair
# Paper scale (BM2CP Sec. 4.1 and OpenCOOD's PointPillars setting) on DAIR-V2X-C (one vehicle + one roadside unit).
# data.root defaults to data/DAIR-V2X-C under the working
# directory; elsewhere: `bm2cp train full-disconet-dair data.root=/path/to/DAIR-V2X-C`. Multi-GPU:
# `torchrun --nproc_per_node=N -m bm2cp.cli train full-disconet-dair` (optim.batch_size is per GPU).
base: base/full-dair.yaml
name: full-disconet-dair
model:
  name: disconet
  params:
    distill: {teacher: runs/full-early-dair}
