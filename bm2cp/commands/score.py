"""Recompute the AP table of a predictions file (written by `bm2cp eval`, see bm2cp.eval.predictions) alone.

AP uses rotated BEV IoU, per-frame greedy matching in score order and VOC all-point interpolation; detections
are ranked globally by score unless --per-frame-order asks for the older code's order. The file is checked
before scoring (sizes from its zip directory and array headers first, then counts, ids and values; see
bm2cp.eval.predictions), and --out before the file is read. Example:

    bm2cp score runs/eval/predictions.npz --iou 0.3 0.5 0.7 --out runs/eval/score.yaml
"""

from __future__ import annotations

import argparse
from pathlib import Path

from bm2cp.eval.evaluator import DEFAULT_IOU_THRESHOLDS, evaluate_frames
from bm2cp.eval.predictions import load_predictions
from bm2cp.eval.report import check_result_path, format_table, write_result
from bm2cp.output_paths import check_output_file

NAME = "score"
HELP = "recompute AP at BEV IoU thresholds from a predictions file"


def _iou(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not 0.0 < value <= 1.0:
        raise argparse.ArgumentTypeError(f"an IoU threshold must be in (0, 1], got {value}")
    return value


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("file", type=Path, metavar="FILE", help="predictions file (.npz)")
    parser.add_argument("--iou", type=_iou, nargs="+", default=list(DEFAULT_IOU_THRESHOLDS), metavar="T",
                        help="BEV IoU thresholds (default: 0.3 0.5 0.7)")
    parser.add_argument("--per-frame-order", action="store_true",
                        help="rank detections in per-frame concatenation order, as the older code did "
                        "(default: global score order)")
    parser.add_argument("--out", type=Path, default=None, metavar="RESULT",
                        help="also write the result to this .yaml/.yml/.json file")


def run(args: argparse.Namespace) -> int:
    if args.out is not None:  # fail before reading a large file, not after scoring it
        check_result_path(args.out)
        check_output_file(args.out, "--out")
    predictions = load_predictions(args.file)
    thresholds = tuple(dict.fromkeys(args.iou))  # drop repeats, keep order
    result = evaluate_frames(predictions.frames, iou_thresholds=thresholds, global_sort=not args.per_frame_order)
    print(format_table(result, title=f"{args.file}"))
    if args.out is not None:
        write_result(args.out, result, extra={"predictions": str(args.file), "metadata": predictions.metadata})
        print(f"wrote {args.out}")
    return 0
