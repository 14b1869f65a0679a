"""Compare two predictions files (written by `bm2cp eval --save-predictions` or `bm2cp replay`) on the same
frames: per BEV IoU threshold, AP(A), AP(B) and the difference AP(A) - AP(B) in points, with its paired 95 %
percentile bootstrap interval over scenes (each replicate draws the same scenes for A and B; bm2cp.eval.bootstrap)
and the share of replicates in which A is ahead.

The files must hold the same frame ids with the same GT boxes (in any order) and group them into the same scenes;
otherwise, and for a missing or corrupt file, the command prints one line naming the file and exits 2. AP is
computed as `bm2cp score` computes it (--iou, --per-frame-order), and with the same --bootstrap-seed the draws are
those of `bm2cp score`. Files written before scene ids were stored resample the scenes read from their frame ids,
else single frames, and the table says so. Example:

    bm2cp compare runs/eval/bm2cp.npz runs/eval/where2comm.npz --out runs/eval/bm2cp-vs-where2comm.yaml
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import Any

from bm2cp.commands.arguments import add_bootstrap_arguments, add_scoring_arguments
from bm2cp.data.io import write_json, write_yaml
from bm2cp.eval.bootstrap import APDifference, ap_difference
from bm2cp.eval.evaluator import EvalResult, process_frames
from bm2cp.eval.pairing import pair_predictions
from bm2cp.eval.predictions import load_predictions
from bm2cp.eval.report import check_result_path
from bm2cp.output_paths import check_output_file

NAME = "compare"
HELP = "compare two predictions files on the same frames: AP difference with a paired bootstrap interval"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("a", type=Path, metavar="A", help="first predictions file (.npz)")
    parser.add_argument("b", type=Path, metavar="B", help="second predictions file (.npz), on the same frames")
    add_scoring_arguments(parser)
    add_bootstrap_arguments(parser)
    parser.add_argument("--out", type=Path, default=None, metavar="RESULT",
                        help="also write the comparison to this .yaml/.yml/.json file")


def _pct(value: float, spec: str = ".2f", sign: str = "") -> str:
    return "n/a" if math.isnan(value) else format(value * 100, sign + spec)


def _label(path: Path, metadata: dict[str, Any]) -> str:
    model = metadata.get("model")
    return f"{path} (model {model})" if isinstance(model, str) and model else str(path)


def format_comparison(*, label_a: str, label_b: str, ra: EvalResult, rb: EvalResult,
                      diff: APDifference | None) -> str:
    """The printed table: one row per IoU threshold with AP(A) %, AP(B) %, the difference in points with its
    interval, and the share of replicates with A ahead; then how the interval was computed."""
    order = "global score order" if ra.global_sort else "per-frame order (older code)"
    lines = [f"A = {label_a}", f"B = {label_b}",
             f"frames {ra.num_frames}   GT boxes {ra.num_gt}   detections A {ra.num_detections}, "
             f"B {rb.num_detections}   ranking: {order}"]
    head = "A - B (points)" if diff is None else f"A - B (points) [{diff.level:.0%} interval]"
    lines.append(f"{'IoU':>5}  {'AP(A) %':>8}  {'AP(B) %':>8}  {head:<32}  {'share A - B > 0' if diff else ''}"
                 .rstrip())
    for t in ra.iou_thresholds:
        d = ra.ap[t] - rb.ap[t]
        cell = _pct(d, sign="+")
        share = ""
        if diff is not None:
            lo, hi = diff.lower[t], diff.upper[t]
            cell += " [n/a]" if math.isnan(lo) else f" [{_pct(lo, '.1f', '+')}, {_pct(hi, '.1f', '+')}]"
            s = diff.share_positive[t]
            share = "n/a" if math.isnan(s) else f"{s:.3f}"
        lines.append(f"{t:>5.2f}  {_pct(ra.ap[t]):>8}  {_pct(rb.ap[t]):>8}  {cell:<32}  {share:>15}".rstrip())
    if diff is not None:
        note = (f"[{diff.level:.0%} interval]: paired percentile bootstrap over {diff.units.describe()}, "
                f"{diff.replicates} replicates, seed {diff.seed}; each replicate resamples the same scenes for A "
                "and B")
        if diff.undefined:
            note += f"; {diff.undefined} replicates without GT left out"
        lines.append(note)
    return "\n".join(lines)


def comparison_dict(*, path_a: Path, path_b: Path, meta_a: dict[str, Any], meta_b: dict[str, Any],
                    ra: EvalResult, rb: EvalResult, diff: APDifference | None) -> dict[str, Any]:
    """The comparison as a plain dict for YAML/JSON: AP as fractions in [0, 1], thresholds as strings ("0.5"),
    undefined values null; ``difference_interval`` only with a bootstrap."""

    def by_t(values: dict[float, float]) -> dict[str, float | None]:
        return {f"{t:g}": None if math.isnan(v) else float(v) for t, v in values.items()}

    out: dict[str, Any] = {
        "a": str(path_a), "b": str(path_b), "metadata_a": meta_a, "metadata_b": meta_b,
        "iou_thresholds": [float(t) for t in ra.iou_thresholds],
        "sort_order": "global" if ra.global_sort else "per_frame",
        "num_frames": ra.num_frames, "num_gt": ra.num_gt,
        "ap_a": by_t(ra.ap), "ap_b": by_t(rb.ap),
        "difference": by_t({t: ra.ap[t] - rb.ap[t] for t in ra.iou_thresholds}),
    }
    if diff is not None:
        out["difference_interval"] = diff.to_dict()
    return out


def run(args: argparse.Namespace) -> int:
    if args.out is not None:  # fail before reading large files, not after scoring them
        check_result_path(args.out)
        check_output_file(args.out, "--out")
    a, b = load_predictions(args.a), load_predictions(args.b)
    paired = pair_predictions(a, b, path_a=args.a, path_b=args.b)
    thresholds = tuple(dict.fromkeys(args.iou))  # drop repeats, keep order
    ea = process_frames(paired.a, iou_thresholds=thresholds, global_sort=not args.per_frame_order)
    eb = process_frames(paired.b, iou_thresholds=thresholds, global_sort=not args.per_frame_order)
    ra, rb = ea.evaluate(), eb.evaluate()
    diff = None
    if args.bootstrap > 0:
        diff = ap_difference(ea.matched(), eb.matched(), units=paired.units, replicates=args.bootstrap,
                             seed=args.bootstrap_seed)
    print(format_comparison(label_a=_label(args.a, a.metadata), label_b=_label(args.b, b.metadata), ra=ra, rb=rb,
                            diff=diff))
    if args.out is not None:
        data = comparison_dict(path_a=args.a, path_b=args.b, meta_a=a.metadata, meta_b=b.metadata, ra=ra, rb=rb,
                               diff=diff)
        (write_json if args.out.suffix.lower() == ".json" else write_yaml)(args.out, data)
        print(f"wrote {args.out}")
    return 0
