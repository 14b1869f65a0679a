"""Do the deblocks' BatchNorm statistics of a multi-scale model fit the maps its head reads?

    .venv/bin/python experiments/bn_recalibration_probe.py RUN_DIR OUT_DIR [--frames N] [KEY=VALUE ...]

In a multi-scale model (:mod:`bm2cp.models.multiscale`) the sender may decode its own *raw* levels (BM2CP's
learned importance head reads them) besides the receiver's *fused* levels, and in training both pass the
deblocks' BatchNorm layers, whose running statistics then average the two distributions; at evaluation the
detection path is normalised with that mix. This probe re-estimates the running statistics of the deblocks'
BatchNorm layers from the detection path alone: it resets them, runs ``--frames`` training frames through the
model in training mode without gradients (BatchNorm's cumulative average, momentum ``None``; the sender's own
decode is a side pass that neither uses nor updates them, :mod:`bm2cp.models.norm_stats`), and writes a run folder
``OUT_DIR`` (the run's ``config.yaml`` and ``checkpoints/step-00000000/model.safetensors``) for ``bm2cp eval``.
It also prints, per layer, the mean absolute change of the running mean and the ratio of the running
variances (new / old). Nothing but the BatchNorm buffers changes.
"""

from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path

import torch
from torch import nn
from torch.utils.data import DataLoader

from bm2cp.engine import builders
from safetensors.torch import save_file

from bm2cp.engine.checkpoint import MODEL_FILE, read_model_metadata
from bm2cp.errors import BM2CPError
from bm2cp.models.multiscale import MultiScaleFeatureFusion


def main(argv: list[str] | None = None) -> int:
    try:
        return _main(argv)
    except BM2CPError as exc:
        print(f"bn_recalibration_probe: error: {exc}", file=sys.stderr)
        return 2


def _main(argv: list[str] | None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", type=Path)
    p.add_argument("out", type=Path)
    p.add_argument("overrides", nargs="*", metavar="KEY=VALUE")
    p.add_argument("--frames", type=int, default=240)
    args = p.parse_intermixed_args(argv)
    if args.out.exists():
        p.error(f"{args.out}: exists; give a new folder")
    cfg, model, weights = builders.trained_model(args.run, args.overrides)
    if not isinstance(model.collaboration, MultiScaleFeatureFusion):
        p.error(f"{args.run}: not a multi-scale model (fusion.multiscale)")
    backbone = model.backbone
    bns = [m for m in backbone.deblocks.modules() if isinstance(m, nn.BatchNorm2d)]
    old = [(bn.running_mean.clone(), bn.running_var.clone()) for bn in bns]
    for bn in bns:
        bn.reset_running_stats()
        bn.momentum = None  # cumulative average over the frames below
    dataset = builders.build_dataset(cfg, "train", training=True, modalities=builders.model_modalities(model))
    n = min(args.frames, len(dataset))
    loader = DataLoader(builders.FrameSubset(dataset, count=n), batch_size=cfg.optim.batch_size,
                        collate_fn=builders.build_collate(cfg))
    model.train()
    with torch.no_grad():
        for batch in loader:
            model(batch)
    model.eval()
    print(f"{cfg.model.name}: deblock BatchNorm statistics re-estimated on {n} training frames ({weights})\n")
    print("| layer | mean abs change of running mean | median var ratio new / old | min | max |")
    print("|---|---|---|---|---|")
    for i, (bn, (m0, v0)) in enumerate(zip(bns, old)):
        ratio = bn.running_var / v0.clamp_min(1e-12)
        print(f"| deblock {i} | {float((bn.running_mean - m0).abs().mean()):.4f} | {float(ratio.median()):.3f} "
              f"| {float(ratio.min()):.3f} | {float(ratio.max()):.3f} |")
    ckpt = args.out / "checkpoints" / "step-00000000"
    ckpt.mkdir(parents=True)
    shutil.copyfile(args.run / "config.yaml", args.out / "config.yaml")
    state = {k: v.detach().to("cpu", copy=True).contiguous() for k, v in model.state_dict().items()}
    save_file(state, str(ckpt / MODEL_FILE), metadata=read_model_metadata(weights))
    print(f"\nwrote {args.out} (bm2cp eval {args.out} ...)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
