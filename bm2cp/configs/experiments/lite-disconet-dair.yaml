# DiscoNet: per-cell edge weights, distilled from a frozen early-fusion teacher.
# Lite (CPU) scale on the synthetic DAIR-V2X-C-like dataset: `bm2cp simulate --preset dair-lite` writes it to
# data/dair-lite, where data.root defaults to; elsewhere: `bm2cp train lite-disconet-dair data.root=PATH`.
# The teacher defaults to the packaged lite-early weights (pretrained:lite-early: the same lite grid and
# channels, trained on opv2v-lite), so one command trains it:
#   bm2cp train lite-disconet-dair
# A teacher trained on the DAIR-like data itself, first:
#   bm2cp train lite-early-dair --out runs/lite-early-dair
#   bm2cp train lite-disconet-dair model.params.distill.teacher=runs/lite-early-dair
base: base/lite-dair.yaml
name: lite-disconet-dair
model:
  name: disconet
  params:
    distill: {teacher: "pretrained:lite-early"}
