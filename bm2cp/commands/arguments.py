"""Argument types shared by the commands (argparse reports their errors as one usage line, exit 2)."""

from __future__ import annotations

import argparse


def number(text: str) -> float:
    """A float; whether it is finite and >= 0 is checked with the other settings (one-line ConfigError)."""
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None


def positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {value}")
    return value


def iou_threshold(text: str) -> float:
    """A BEV IoU threshold in (0, 1]."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not 0.0 < value <= 1.0:
        raise argparse.ArgumentTypeError(f"an IoU threshold must be in (0, 1], got {value}")
    return value


def non_negative_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {value}")
    return value


def add_scoring_arguments(parser: argparse.ArgumentParser) -> None:
    """``--iou T ...`` and ``--per-frame-order``: how a predictions file is scored (``score``, ``compare``)."""
    from bm2cp.eval.evaluator import DEFAULT_IOU_THRESHOLDS

    parser.add_argument("--iou", type=iou_threshold, nargs="+", default=list(DEFAULT_IOU_THRESHOLDS), metavar="T",
                        help="BEV IoU thresholds (default: 0.3 0.5 0.7)")
    parser.add_argument("--per-frame-order", action="store_true",
                        help="rank detections in per-frame concatenation order, as the older code did "
                        "(default: global score order)")


def add_bootstrap_arguments(parser: argparse.ArgumentParser) -> None:
    """``--bootstrap N`` and ``--bootstrap-seed S``: the replicates and seed of AP's bootstrap intervals over
    scenes (bm2cp.eval.bootstrap)."""
    from bm2cp.eval.bootstrap import DEFAULT_REPLICATES, DEFAULT_SEED

    parser.add_argument("--bootstrap", type=non_negative_int, default=DEFAULT_REPLICATES, metavar="N",
                        help="replicates of the 95%% bootstrap interval of each AP, resampling scenes "
                        f"(default {DEFAULT_REPLICATES}; 0: no interval)")
    parser.add_argument("--bootstrap-seed", type=non_negative_int, default=DEFAULT_SEED, metavar="S",
                        help=f"seed of the bootstrap's draws (default {DEFAULT_SEED})")


def add_import_argument(parser: argparse.ArgumentParser) -> None:
    """``--import MODULE`` (repeatable): a module of another package to import first, whose import registers
    methods or parts (:mod:`bm2cp.plugins`); collected in ``args.imports``."""
    parser.add_argument("--import", dest="imports", action="append", default=[], metavar="MODULE",
                        help="import MODULE first: a module of another package that registers methods or parts "
                        "(repeatable; kept in the run's config like the experiment's imports:)")


def apply_imports(cfg, imports: list[str]) -> None:
    """Import ``imports`` (``--import``) and add them to ``cfg.imports`` (an ExperimentConfig), after its own."""
    from bm2cp.plugins import import_modules, merged

    import_modules(imports, where="--import")
    cfg.imports = merged(cfg.imports, imports)
