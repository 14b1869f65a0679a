"""Where an attention fusion puts its weight on the cells of GT boxes, by who sees each box, on real frames.

The lite attention, Where2comm and BM2CP models fuse warped agent maps by ego-query attention per cell
(:class:`~bm2cp.models.fusion.attention.AttentionFusion`: ``x_ego + out(sum_a w_a v(x_a))``). Late fusion of
the same weights' own per-agent boxes (``bm2cp eval RUN --fusion late``) finds more of the boxes that only
collaborators see, and places them tighter, than the fusion does. This probe measures what the fusion does
with those boxes: over ``--frames`` frames spread evenly over a split it hooks the fusion's input (every agent's
map warped into the ego frame, and which cells each agent holds) and, on the ego-grid cells whose centre lies
inside a GT box, averages over heads and cells:
- ``held``: the share of cells that a collaborator who sees the box (>= ``--min-points`` of its LiDAR points
  in the box, clean poses as in ``bm2cp.eval.visibility``) holds: sent and received, so inside its own BEV
  grid (dense communication) and selected (Where2comm, BM2CP);
- the softmax weight on the ego, on the collaborators that see the box, and on the other collaborators, at
  the cells where some collaborator is held (elsewhere the ego's weight is exactly 1);
- ``uniform``: the mean of 1 / (agents held at the cell), the weight every agent would get from a uniform
  softmax;
- ``largest weight per head``: each head's largest weight over the agents, averaged: near 1 when every head
  picks one agent (heads that pick different agents also average to a split), near ``uniform`` when they
  mix.
Boxes are grouped as in ``bm2cp.eval.visibility`` (ego only / ego and others / others only / nobody). Run::

    python experiments/fusion_probe.py runs/attention data.root=data/opv2v-lite --split validate --frames 40
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import torch

from bm2cp.engine import builders
from bm2cp.errors import BM2CPError
from bm2cp.eval.visibility import GROUPS
from bm2cp.geometry.boxes import points_in_boxes
from bm2cp.models.fusion.attention import AttentionFusion

COLUMNS = ("boxes", "cells", "held by a seeing collaborator (%)", "ego weight", "seeing collaborators' weight",
           "other collaborators' weight", "uniform weight", "largest weight per head")


def seen_by(sample, *, min_points: int) -> np.ndarray:
    """(A, M) bool: agent a has >= ``min_points`` LiDAR points in GT box m (clean poses, ego frame)."""
    gt = np.asarray(sample.gt_boxes, dtype=np.float64).reshape(-1, 7)
    out = np.zeros((len(sample.agents), len(gt)), dtype=bool)
    for a, agent in enumerate(sample.agents):
        if agent.points is None or len(agent.points) == 0 or len(gt) == 0:
            continue
        t = np.asarray(sample.to_ego_clean[a], dtype=np.float64)
        xyz = np.asarray(agent.points, dtype=np.float64)[:, :3] @ t[:3, :3].T + t[:3, 3]
        out[a] = points_in_boxes(xyz, gt).sum(0) >= min_points
    return out


def box_cells(gt: np.ndarray, pc_range, h: int, w: int) -> list[np.ndarray]:
    """Flat indices (iy * w + ix) of the cells of an (h, w) map over ``pc_range`` whose centre is in each box."""
    x0, y0, _, x1, y1, _ = pc_range
    xs = x0 + (np.arange(w) + 0.5) * (x1 - x0) / w
    ys = y0 + (np.arange(h) + 0.5) * (y1 - y0) / h
    gx, gy = np.meshgrid(xs, ys)
    cells = []
    for box in gt:
        near = np.flatnonzero((np.abs(gx - box[0]) <= 4) & (np.abs(gy - box[1]) <= 4))  # within any car's reach
        centres = np.stack([gx.reshape(-1)[near], gy.reshape(-1)[near], np.full(len(near), box[2])], axis=1)
        cells.append(near[points_in_boxes(centres, box[None])[:, 0]])
    return cells


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", type=Path, help="a run folder (config.yaml + checkpoints/) of an attention-fusion model")
    ap.add_argument("overrides", nargs="*", help="KEY=VALUE config overrides, e.g. data.root=...")
    ap.add_argument("--split", default="validate")
    ap.add_argument("--frames", type=int, default=40)
    ap.add_argument("--min-points", type=int, default=5)
    args = ap.parse_args()
    torch.set_num_threads(1)
    try:
        cfg, model, weights_file = builders.trained_model(args.run, [*args.overrides, "data.num_workers=0"])
        dataset = builders.build_dataset(cfg, args.split, training=False, modalities=builders.model_modalities(model))
    except BM2CPError as err:
        sys.exit(str(err))
    model.eval()
    fusion = next((m for m in model.modules() if isinstance(m, AttentionFusion)), None)
    if fusion is None:
        sys.exit(f"{args.run}: the model ({cfg.model.name}) has no attention fusion")
    seen_inputs: list[tuple[torch.Tensor, torch.Tensor]] = []
    fusion.register_forward_pre_hook(lambda mod, inp: seen_inputs.append((inp[0].detach(), inp[1].detach())))
    collate = builders.build_collate(cfg)
    pc_range = model.head.grid.pc_range  # the fused maps' grid (ego frame)
    # per group: boxes, cells, held cells, and over cells with a collaborator held: count, ego, seeing, other,
    # uniform, largest per head
    acc = {g: np.zeros(9) for g in GROUPS}
    frames = np.unique(np.linspace(0, len(dataset) - 1, min(args.frames, len(dataset))).round().astype(int))
    for i in frames.tolist():
        batch = collate([dataset[i]])
        with torch.no_grad():
            model(batch)
        x, mask = seen_inputs.pop()
        sample = batch.samples[0]
        gt = np.asarray(sample.gt_boxes, dtype=np.float64).reshape(-1, 7)
        if len(gt) == 0:
            continue
        a, _, h, w = x.shape
        with torch.no_grad():
            _, weights = fusion.attention.scores(x[None], mask[None])
        peak = weights[0].amax(dim=0).mean(dim=0).reshape(h * w).numpy()  # (cells,) each head's largest, mean
        weights = weights[0].mean(dim=1).reshape(a, h * w).numpy()  # (A, cells), mean over heads
        held = (mask[:, 0] > 0).reshape(a, h * w).numpy()
        sees = seen_by(sample, min_points=args.min_points)
        ego_sees, others_see = sees[0], sees[1:].any(0)
        group = np.where(ego_sees & ~others_see, 0, np.where(ego_sees & others_see, 1, np.where(others_see, 2, 3)))
        for m, cells in enumerate(box_cells(gt, pc_range, h, w)):
            if len(cells) == 0:
                continue
            r = acc[GROUPS[group[m]]]
            r[0] += 1
            r[1] += len(cells)
            seeing = np.zeros(a, dtype=bool)
            seeing[1:] = sees[1:, m]
            r[2] += held[seeing][:, cells].any(0).sum() if seeing.any() else 0
            shared = held[1:, cells].any(0)
            if not shared.any():
                continue
            c = cells[shared]
            other = ~seeing
            other[0] = False
            r[3] += len(c)
            r[4] += weights[0, c].sum()
            r[5] += weights[seeing][:, c].sum()
            r[6] += weights[other][:, c].sum()
            r[7] += (1.0 / held[:, c].sum(0)).sum()
            r[8] += peak[c].sum()
    print(f"{weights_file} on {args.split}, {len(frames)} frames spread over it (eval mode); weights are "
          "means over heads and over the box cells where some collaborator is held")
    print("| group | " + " | ".join(COLUMNS) + " |\n" + "|---" * (len(COLUMNS) + 1) + "|")
    for g in GROUPS:
        r = acc[g]
        if r[0] == 0:
            continue
        n = max(r[3], 1)
        sent = 100 * r[2] / r[1] if g in ("ego and others", "others only") else float("nan")
        print(f"| {g} | {int(r[0])} | {int(r[1])} | {sent:.1f} | {r[4] / n:.3f} | {r[5] / n:.3f} | {r[6] / n:.3f} | "
              f"{r[7] / n:.3f} | {r[8] / n:.3f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
