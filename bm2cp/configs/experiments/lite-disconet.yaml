# DiscoNet: dense BEV features, per-cell edge weights softmaxed over agents (fusion.disconet), distilled from a
# frozen early-fusion teacher (model.params.distill). Two stages, the teacher first:
#   bm2cp train lite-early --out runs/lite-early
#   bm2cp train lite-disconet model.params.distill.teacher=runs/lite-early --out runs/lite-disconet
# (distill.teacher: the teacher's run folder, checkpoint folder or model.safetensors, relative to the working
# directory; its default below is lite-early's default run folder. Only training reads it: the student's
# checkpoint evaluates without it.)
# Lite (CPU) scale on the synthetic OPV2V-like dataset: `bm2cp simulate` writes it to data/opv2v-lite, where
# data.root defaults to (relative to the working directory); elsewhere: `bm2cp train lite-disconet data.root=PATH`.
base: base/lite.yaml
name: lite-disconet
model:
  name: disconet
  params:
    distill: {teacher: runs/lite-early}
