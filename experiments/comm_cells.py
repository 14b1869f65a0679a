"""Which BEV cells BM2CP's collaborators send, and whether its importance map is calibrated.

    .venv/bin/python experiments/comm_cells.py RUN_DIR [--split validate] [--frames N] [KEY=VALUE ...]

For a trained run of ``bm2cp`` (or a variant), runs the model over a split and counts, for every collaborator
(not the ego, which sends nothing), its cells on objects (cell centre inside a GT box moved into the
collaborator's frame, :func:`bm2cp.models.comm.importance.box_footprint`) and the other cells, by the cell's
modality (hybrid / LiDAR / camera / normal), and how many of each it sent. It then prints the reliability of
the importance map over every agent's cells: per bin of predicted probability, the observed share of object
cells, and the expected calibration error (ECE); then how well it ranks: the ROC AUC of the importance on object
against background cells (from 1,000-bin histograms of the collaborators' non-empty cells, and of the
hybrid ones), and the share of the sent cells that lie on objects. ``KEY=VALUE`` overrides (``data.root=...``,
``model.params.preference.lidar_threshold=...``) apply to the run's config.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import torch
from torch.utils.data import DataLoader

from bm2cp.engine import builders
from bm2cp.engine.checkpoint import load_model_weights, resolve_checkpoint
from bm2cp.engine.experiment import load_experiment
from bm2cp.errors import BM2CPError
from bm2cp.models.agent_gt import agent_frame_gt
from bm2cp.models.comm.importance import importance_targets
from bm2cp.models.parts import CellModality, sample_offsets

BINS = 10
#: Histogram bins of the importance for the ranking AUC.
AUC_BINS = 1000


def histogram_auc(pos: torch.Tensor, neg: torch.Tensor) -> float:
    """ROC AUC from histograms (same bins, ascending) of the positives' and negatives' scores: P(pos > neg) +
    P(pos == neg bin) / 2."""
    p, n = pos.double(), neg.double()
    if float(p.sum()) == 0 or float(n.sum()) == 0:
        return float("nan")
    below = torch.cumsum(n, 0) - n  # negatives in strictly lower bins
    return float(((p * below).sum() + 0.5 * (p * n).sum()) / (p.sum() * n.sum()))


def main(argv: list[str] | None = None) -> int:
    try:
        return _main(argv)
    except BM2CPError as exc:
        print(f"comm_cells: error: {exc}", file=sys.stderr)
        return 2


def _main(argv: list[str] | None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", type=Path)
    p.add_argument("overrides", nargs="*", metavar="KEY=VALUE")
    p.add_argument("--split", default="validate")
    p.add_argument("--frames", type=int, default=0, help="N evenly spaced frames only (0 = all)")
    args = p.parse_intermixed_args(argv)
    weights, _ = resolve_checkpoint(args.run)
    cfg = load_experiment(args.run / "config.yaml", args.overrides)
    model = builders.build_model(cfg)
    load_model_weights(model, weights, model_name=cfg.model.name)
    model.eval()
    comm = model.communication
    if getattr(comm, "importance", None) is None:
        p.error(f"{args.run}: the model has no importance head (preference.importance: learned)")
    seen: dict[str, torch.Tensor] = {}
    forward = comm.forward

    def spy(features, **kwargs):
        seen["modality"] = features.modality
        return forward(features, **kwargs)

    comm.forward = spy
    dataset = builders.build_dataset(cfg, args.split, training=False, modalities=builders.model_modalities(model))
    n = len(dataset) if args.frames <= 0 else min(args.frames, len(dataset))
    loader = DataLoader(builders.FrameSubset(dataset, count=n) if n < len(dataset) else dataset,
                        batch_size=1, collate_fn=builders.build_collate(cfg))
    cats = sorted(CellModality)
    counts = torch.zeros(len(cats), 2, 2, dtype=torch.long)  # modality, on object, sent
    rel = torch.zeros(BINS, 3, dtype=torch.float64)  # cells, predicted sum, object cells
    hist = torch.zeros(2, 2, AUC_BINS, dtype=torch.float64)  # (all non-empty, hybrid), (background, object)
    with torch.no_grad():
        for batch in loader:
            out = model(batch)
            grid = model.head.grid
            target = importance_targets(agent_frame_gt(batch, grid), grid).bool()
            prob = torch.sigmoid(out.importance).double()
            b = torch.clamp((prob * BINS).long(), max=BINS - 1)
            rel[:, 0] += torch.bincount(b.reshape(-1), minlength=BINS).double()
            rel[:, 1] += torch.bincount(b.reshape(-1), weights=prob.reshape(-1), minlength=BINS)
            rel[:, 2] += torch.bincount(b.reshape(-1), weights=target.reshape(-1).double(), minlength=BINS)
            collab = torch.ones(target.shape[0], dtype=torch.bool)
            collab[sample_offsets(batch.record_len)] = False
            modality, sent = seen["modality"][collab], out.comm_mask[collab] > 0
            obj = target[collab]
            fine = torch.clamp((prob[collab] * AUC_BINS).long(), max=AUC_BINS - 1)
            for r, rows in enumerate((modality != int(CellModality.NORMAL), modality == int(CellModality.HYBRID))):
                for o in (0, 1):
                    hist[r, o] += torch.bincount(fine[rows & (obj == bool(o))], minlength=AUC_BINS).double()
            for k, c in enumerate(cats):
                for o in (0, 1):
                    sel = (modality == int(c)) & (obj == bool(o))
                    counts[k, o, 0] += int(sel.sum())
                    counts[k, o, 1] += int((sel & sent).sum())
    print(f"{cfg.model.name} on {n} frames of {args.split} ({weights})\n")
    print("Collaborators' cells: sent / all, by modality (object = cell centre inside a GT box)\n")
    print("| modality | object cells | sent | background cells | sent |")
    print("|---|---|---|---|---|")
    for k, c in enumerate(cats):
        (bg, bg_sent), (ob, ob_sent) = counts[k].tolist()
        print(f"| {c.name.lower()} | {ob} | {_pct(ob_sent, ob)} | {bg} | {_pct(bg_sent, bg)} |")
    tot = counts.sum(dim=0)
    print(f"| all | {int(tot[1, 0])} | {_pct(int(tot[1, 1]), int(tot[1, 0]))} | {int(tot[0, 0])} "
          f"| {_pct(int(tot[0, 1]), int(tot[0, 0]))} |")
    print("\nImportance reliability over every agent's cells\n")
    print("| predicted | cells | mean predicted | object share |")
    print("|---|---|---|---|")
    ece = 0.0
    for i in range(BINS):
        cells, psum, pos = rel[i].tolist()
        if cells == 0:
            continue
        ece += abs(psum - pos) / float(rel[:, 0].sum())
        print(f"| {i / BINS:.1f}-{(i + 1) / BINS:.1f} | {int(cells)} | {psum / cells:.3f} | {pos / cells:.3f} |")
    print(f"\nECE {ece:.4f}")
    on_obj, sent_all = int(tot[1, 1]), int(tot[0, 1] + tot[1, 1])
    print(f"\nImportance ranking (collaborators' cells): ROC AUC object vs background {histogram_auc(hist[0, 1], hist[0, 0]):.3f} "
          f"(non-empty cells), {histogram_auc(hist[1, 1], hist[1, 0]):.3f} (hybrid cells); sent cells on objects "
          f"{_pct(on_obj, sent_all)} ({on_obj} of {sent_all})")
    return 0


def _pct(a: int, b: int) -> str:
    return f"{100.0 * a / b:.1f} %" if b else "-"


if __name__ == "__main__":
    raise SystemExit(main())
