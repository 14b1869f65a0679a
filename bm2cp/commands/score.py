"""Recompute the AP table of a predictions file (written by `bm2cp eval`, see bm2cp.eval.predictions) alone.

AP uses rotated BEV IoU, per-frame greedy matching in score order and VOC all-point interpolation; detections
are ranked globally by score unless --per-frame-order asks for the older code's order. The file is checked
before scoring (sizes from its zip directory and array headers first, then counts, ids and values; see
bm2cp.eval.predictions), and --out before the file is read.

Each AP comes with its 95 % percentile bootstrap interval over scenes (bm2cp.eval.bootstrap: --bootstrap N
replicates, 0 for none, seeded by --bootstrap-seed), written to --out as `ap_interval`. The scenes are those
stored in the file; for files written before scene ids were stored, they are read from the frame ids
(split/scenario/timestamp), else each frame is resampled on its own, and the table says which. Example:

    bm2cp score runs/eval/predictions.npz --iou 0.3 0.5 0.7 --out runs/eval/score.yaml
"""

from __future__ import annotations

import argparse
from pathlib import Path

from bm2cp.commands.arguments import add_bootstrap_arguments, add_scoring_arguments
from bm2cp.eval.bootstrap import ap_intervals
from bm2cp.eval.evaluator import process_frames
from bm2cp.eval.predictions import load_predictions
from bm2cp.eval.report import check_result_path, format_table, write_result
from bm2cp.eval.scenes import prediction_units
from bm2cp.output_paths import check_output_file

NAME = "score"
HELP = "recompute AP at BEV IoU thresholds from a predictions file"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("file", type=Path, metavar="FILE", help="predictions file (.npz)")
    add_scoring_arguments(parser)
    add_bootstrap_arguments(parser)
    parser.add_argument("--out", type=Path, default=None, metavar="RESULT",
                        help="also write the result to this .yaml/.yml/.json file")


def run(args: argparse.Namespace) -> int:
    if args.out is not None:  # fail before reading a large file, not after scoring it
        check_result_path(args.out)
        check_output_file(args.out, "--out")
    predictions = load_predictions(args.file)
    thresholds = tuple(dict.fromkeys(args.iou))  # drop repeats, keep order
    evaluator = process_frames(predictions.frames, iou_thresholds=thresholds, global_sort=not args.per_frame_order)
    result = evaluator.evaluate()
    intervals = None
    if args.bootstrap > 0:
        intervals = ap_intervals(evaluator.matched(), units=prediction_units(frames=predictions.frames),
                                 replicates=args.bootstrap, seed=args.bootstrap_seed)
    print(format_table(result, title=f"{args.file}", intervals=intervals))
    if args.out is not None:
        write_result(args.out, result, extra={"predictions": str(args.file), "metadata": predictions.metadata},
                     intervals=intervals)
        print(f"wrote {args.out}")
    return 0
