"""Validate an OPV2V / V2XSet or DAIR-V2X-C dataset folder (format detected from what is on disk).

Every file is read the way the training readers read it; the command keeps going past errors and prints a
table of counts per split (scenarios, frames, agents, cameras, boxes, points), every problem with its file
(also what a reader would leave out, such as sensor files whose frame YAML is missing, and a split without
frames), and the first warnings (missing sensor files and other things the readers tolerate).

Exit code: 0 no problem, 1 problems found, 2 the path is not a dataset folder.

Examples:
  bm2cp check-dataset data/opv2v
  bm2cp check-dataset data/dair --max-frames 200 --quick
"""

from __future__ import annotations

import argparse
import sys

from bm2cp.data.check import check_dataset

NAME = "check-dataset"
HELP = "validate an OPV2V or DAIR-V2X-C folder and report every problem"


def _positive_int(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError("must be at least 1")
    return value


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("path", help="dataset root (OPV2V: holds train/validate/test; DAIR: holds cooperative/)")
    parser.add_argument("--max-frames", type=_positive_int, default=None, metavar="N",
                        help="check at most N frames per split, spread evenly (default: all)")
    parser.add_argument("--quick", action="store_true",
                        help="check metadata and calibration only; point clouds and images are not decoded "
                             "(image headers are read, to match image sizes with intrinsics)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")


def run(args: argparse.Namespace) -> int:
    report = check_dataset(args.path, max_frames=args.max_frames, quick=args.quick,
                           progress=not args.no_progress and sys.stderr.isatty())
    print(report.render())
    return 0 if report.ok else 1
