"""Evaluation results as files (YAML / JSON, atomic) and as a printed table (AP in percent, as papers report),
with the bootstrap intervals of AP (:mod:`bm2cp.eval.bootstrap`) where they were computed.

Result files hold the intervals in their own top-level field ``ap_interval`` (right after ``ap``, which stays a
mapping of threshold -> AP): ``method``, ``level``, ``replicates``, ``seed``, ``unit`` ("scene" or "frame"),
``units``, ``unit_source``, ``undefined_replicates`` and ``lower`` / ``upper`` (threshold -> AP in [0, 1]).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from bm2cp.data.io import write_json, write_yaml
from bm2cp.errors import DataFormatError
from bm2cp.eval.bootstrap import APIntervals
from bm2cp.eval.evaluator import EvalResult


RESULT_SUFFIXES = (".yaml", ".yml", ".json")
#: The result files' field of the bootstrap intervals of AP.
INTERVAL_KEY = "ap_interval"


def check_result_path(path: str | Path) -> Path:
    """``path`` as a Path if its suffix names a result format, else DataFormatError (check before a long job)."""
    path = Path(path)
    if path.suffix.lower() not in RESULT_SUFFIXES:
        raise DataFormatError(path, "unknown result format: use a .yaml, .yml or .json file name")
    return path


def with_intervals(data: dict[str, Any], intervals: APIntervals | None) -> dict[str, Any]:
    """``data`` (a result dict with an ``ap`` key) with ``intervals.to_dict()`` as :data:`INTERVAL_KEY` right
    after ``ap``; ``data`` itself when ``intervals`` is None."""
    if intervals is None:
        return data
    out: dict[str, Any] = {}
    for key, value in data.items():
        out[key] = value
        if key == "ap":
            out[INTERVAL_KEY] = intervals.to_dict()
    out.setdefault(INTERVAL_KEY, intervals.to_dict())
    return out


def write_result(path: str | Path, result: EvalResult, *, extra: dict | None = None,
                 intervals: APIntervals | None = None) -> None:
    """Write ``result.to_dict()`` (plus ``extra`` top-level keys, e.g. the source file, and the bootstrap
    ``intervals`` as ``ap_interval``) to ``.yaml``/``.yml`` or ``.json``, atomically. AP values are fractions
    in [0, 1]; undefined values are null."""
    path = check_result_path(path)
    data = with_intervals(result.to_dict(), intervals)
    if extra:
        data = {**extra, **data}
    if path.suffix.lower() == ".json":
        write_json(path, data)
    else:
        write_yaml(path, data)


def _fmt(value: float | None, spec: str) -> str:
    return "n/a" if value is None or math.isnan(value) else format(value, spec)


def interval_text(lower: float, upper: float, *, scale: float = 100.0, spec: str = ".1f") -> str:
    """``[84.1, 88.9]``: an interval in percent (``scale`` 100), ``[n/a]`` when undefined."""
    if math.isnan(lower) or math.isnan(upper):
        return "[n/a]"
    return f"[{format(lower * scale, spec)}, {format(upper * scale, spec)}]"


def interval_note(intervals: APIntervals) -> str:
    """The line under a table that says how its intervals were computed."""
    note = (f"[{intervals.level:.0%} interval]: percentile bootstrap over {intervals.units.describe()}, "
            f"{intervals.replicates} replicates, seed {intervals.seed}")
    if intervals.undefined:
        note += f"; {intervals.undefined} replicates without GT left out"
    return note


def format_table(result: EvalResult, *, title: str | None = None, intervals: APIntervals | None = None) -> str:
    """A fixed-width text table: one row per IoU threshold (AP %, with its bootstrap interval when
    ``intervals`` is given, recall %, TP), then the counts and Comm."""
    lines = [title] if title else []
    order = "global score order" if result.global_sort else "per-frame order (older code)"
    lines.append(f"frames {result.num_frames}   GT boxes {result.num_gt}   detections {result.num_detections}"
                 f"   ranking: {order}")
    width = 8 if intervals is None else 21  # "100.00 [100.0, 100.0]"
    head = "AP (%)" if intervals is None else f"AP (%) [{intervals.level:.0%} interval]"
    lines.append(f"{'IoU':>5}  {head:>{width}}  {'recall (%)':>10}  {'TP':>7}")
    for t in result.iou_thresholds:
        ap = result.ap[t] * 100 if not math.isnan(result.ap[t]) else float("nan")
        rec = result.recall[t] * 100 if not math.isnan(result.recall[t]) else float("nan")
        ap_text = _fmt(ap, '8.2f')
        if intervals is not None:
            ap_text = f"{_fmt(ap, '6.2f'):>6} {interval_text(intervals.lower[t], intervals.upper[t]):<14}"
        lines.append(f"{t:>5.2f}  {ap_text:>{width}}  {_fmt(rec, '10.2f'):>10}  {result.true_positives[t]:>7d}")
    if intervals is not None:
        lines.append(interval_note(intervals))
    if result.comm_frames:
        lines.append(f"Comm log2(elements) {_fmt(result.comm_log2, '.2f')}   mean elements/frame "
                     f"{_fmt(result.mean_elements, '.1f')}   mean bytes/frame {_fmt(result.mean_bytes, '.1f')}"
                     f"   ({result.comm_frames} frames)")
        if result.mean_nonzero is not None:
            lines.append(f"Comm log2(L0, the paper's) {_fmt(result.comm_log2_l0, '.2f')}   mean non-zero values/frame "
                         f"{_fmt(result.mean_nonzero, '.1f')}")
    else:
        lines.append("Comm: not measured")
    return "\n".join(lines)
