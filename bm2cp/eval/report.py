"""Evaluation results as files (YAML / JSON, atomic) and as a printed table (AP in percent, as papers report)."""

from __future__ import annotations

import math
from pathlib import Path

from bm2cp.data.io import write_json, write_yaml
from bm2cp.errors import DataFormatError
from bm2cp.eval.evaluator import EvalResult


RESULT_SUFFIXES = (".yaml", ".yml", ".json")


def check_result_path(path: str | Path) -> Path:
    """``path`` as a Path if its suffix names a result format, else DataFormatError (check before a long job)."""
    path = Path(path)
    if path.suffix.lower() not in RESULT_SUFFIXES:
        raise DataFormatError(path, "unknown result format: use a .yaml, .yml or .json file name")
    return path


def write_result(path: str | Path, result: EvalResult, *, extra: dict | None = None) -> None:
    """Write ``result.to_dict()`` (plus ``extra`` top-level keys, e.g. the source file) to ``.yaml``/``.yml``
    or ``.json``, atomically. AP values are fractions in [0, 1]; undefined values are null."""
    path = check_result_path(path)
    data = result.to_dict()
    if extra:
        data = {**extra, **data}
    if path.suffix.lower() == ".json":
        write_json(path, data)
    else:
        write_yaml(path, data)


def _fmt(value: float | None, spec: str) -> str:
    return "n/a" if value is None or math.isnan(value) else format(value, spec)


def format_table(result: EvalResult, *, title: str | None = None) -> str:
    """A fixed-width text table: one row per IoU threshold (AP %, recall %, TP), then the counts and Comm."""
    lines = [title] if title else []
    order = "global score order" if result.global_sort else "per-frame order (older code)"
    lines.append(f"frames {result.num_frames}   GT boxes {result.num_gt}   detections {result.num_detections}"
                 f"   ranking: {order}")
    lines.append(f"{'IoU':>5}  {'AP (%)':>8}  {'recall (%)':>10}  {'TP':>7}")
    for t in result.iou_thresholds:
        ap = result.ap[t] * 100 if not math.isnan(result.ap[t]) else float("nan")
        rec = result.recall[t] * 100 if not math.isnan(result.recall[t]) else float("nan")
        lines.append(f"{t:>5.2f}  {_fmt(ap, '8.2f'):>8}  {_fmt(rec, '10.2f'):>10}  {result.true_positives[t]:>7d}")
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
