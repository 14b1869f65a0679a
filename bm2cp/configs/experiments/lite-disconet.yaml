# DiscoNet: dense BEV features, per-cell edge weights softmaxed over agents (fusion.disconet), distilled from a
# frozen early-fusion teacher (model.params.distill). The teacher defaults to the packaged lite-early weights
# (pretrained:lite-early, trained on opv2v-lite: bm2cp/pretrained/manifest.yaml), so one command trains it:
#   bm2cp train lite-disconet --out runs/lite-disconet
# With a teacher of your own (the same grid and channels), trained first:
#   bm2cp train lite-early --out runs/lite-early
#   bm2cp train lite-disconet model.params.distill.teacher=runs/lite-early --out runs/lite-disconet
# (distill.teacher: pretrained:<name>, or the teacher's run folder, checkpoint folder or model.safetensors,
# relative to the working directory. Only training reads it: the student's checkpoint evaluates without it.)
# Lite (CPU) scale on the synthetic OPV2V-like dataset: `bm2cp simulate` writes it to data/opv2v-lite, where
# data.root defaults to (relative to the working directory); elsewhere: `bm2cp train lite-disconet data.root=PATH`.
base: base/lite.yaml
name: lite-disconet
model:
  name: disconet
  params:
    distill: {teacher: "pretrained:lite-early"}
