"""Predictions files: every frame's detections and GT in one NPZ, so AP can be recomputed without the model.

Layout (format ``bm2cp-predictions``, version 1; F frames, D = sum of K detections, G = sum of M GT boxes;
frames are stored back to back, frame f owning rows ``sum(counts[:f]) : sum(counts[:f + 1])``)::

    format        ()      str      "bm2cp-predictions"
    version       ()      int64    1
    frame_ids     (F,)    str      e.g. "test/2021_08_18_19_48_05/000069"
    pred_counts   (F,)    int64    K per frame
    pred_boxes    (D, 7)  float64  (x, y, z, l, w, h, yaw) in the frame's evaluation (ego LiDAR) frame
    pred_scores   (D,)    float64
    gt_counts     (F,)    int64    M per frame
    gt_boxes      (G, 7)  float64  same frame as the predictions
    num_elements  (F,)    float64  elements sent to the ego in that frame, NaN = not measured
    num_bytes     (F,)    float64  bytes sent to the ego in that frame, NaN = not measured
    num_nonzero   (F,)    float64  non-zero feature values (L0, the paper's Comm count) sent to the ego,
                                   NaN = not measured; optional (files written before it have none)
    metadata      ()      str      a JSON object (model, dataset, split, ...)

Only plain numeric and unicode arrays are stored; loading uses ``np.load(allow_pickle=False)`` and any
missing, corrupt, truncated or inconsistent file raises :class:`~bm2cp.errors.DataFormatError`.
"""

from __future__ import annotations

import io
import json
import math
import zipfile
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from bm2cp.data.io import atomic_write_bytes
from bm2cp.errors import DataFormatError
from bm2cp.geometry.boxes import as_boxes, as_numpy

FORMAT_NAME = "bm2cp-predictions"
FORMAT_VERSION = 1
_KEYS = ("format", "version", "frame_ids", "pred_counts", "pred_boxes", "pred_scores", "gt_counts", "gt_boxes",
         "num_elements", "num_bytes", "metadata")
_OPTIONAL_KEYS = ("num_nonzero",)


@dataclass(kw_only=True)
class FramePredictions:
    """One frame's detections and GT, all in the frame's evaluation frame (ego LiDAR).

    Attributes:
        frame_id: a unique name of the frame.
        pred_boxes: (K, 7) float64; pred_scores: (K,) float64; gt_boxes: (M, 7) float64.
        num_elements, num_bytes: what collaborators sent to the ego in this frame (None = not measured).
        num_nonzero: the non-zero feature values (L0) among them (None = not measured).
    """

    frame_id: str
    pred_boxes: np.ndarray
    pred_scores: np.ndarray
    gt_boxes: np.ndarray
    num_elements: float | None = None
    num_bytes: float | None = None
    num_nonzero: float | None = None


@dataclass(kw_only=True)
class PredictionSet:
    """A loaded predictions file: its frames in stored order and its metadata."""

    frames: list[FramePredictions]
    metadata: dict[str, Any] = field(default_factory=dict)


def _optional(value: float | None) -> float:
    return float("nan") if value is None else float(value)


def save_predictions(path: str | Path, frames: Sequence[FramePredictions], *,
                     metadata: dict[str, Any] | None = None) -> None:
    """Write ``frames`` to ``path`` (NPZ, compressed, atomic). ``metadata`` must be JSON-serialisable."""
    pred = [as_boxes(f.pred_boxes, "pred_boxes") for f in frames]
    scores = [as_numpy(f.pred_scores).reshape(-1) for f in frames]
    gt = [as_boxes(f.gt_boxes, "gt_boxes") for f in frames]
    for f, b, s in zip(frames, pred, scores):
        if len(b) != len(s):
            raise ValueError(f"frame {f.frame_id!r}: {len(b)} boxes but {len(s)} scores")
    ids = [str(f.frame_id) for f in frames]
    if len(set(ids)) != len(ids):
        raise ValueError("frame ids must be unique")
    arrays = {
        "format": np.array(FORMAT_NAME),
        "version": np.array(FORMAT_VERSION, dtype=np.int64),
        "frame_ids": np.array(ids, dtype=str) if ids else np.zeros(0, dtype="<U1"),
        "pred_counts": np.array([len(b) for b in pred], dtype=np.int64),
        "pred_boxes": np.concatenate(pred) if pred else np.zeros((0, 7)),
        "pred_scores": np.concatenate(scores) if scores else np.zeros(0),
        "gt_counts": np.array([len(b) for b in gt], dtype=np.int64),
        "gt_boxes": np.concatenate(gt) if gt else np.zeros((0, 7)),
        "num_elements": np.array([_optional(f.num_elements) for f in frames], dtype=np.float64),
        "num_bytes": np.array([_optional(f.num_bytes) for f in frames], dtype=np.float64),
        "num_nonzero": np.array([_optional(f.num_nonzero) for f in frames], dtype=np.float64),
        "metadata": np.array(json.dumps(metadata or {}, sort_keys=True)),
    }
    buffer = io.BytesIO()
    np.savez_compressed(buffer, **arrays)
    atomic_write_bytes(Path(path), buffer.getvalue())


def _read_arrays(path: Path) -> dict[str, np.ndarray]:
    if not path.is_file():
        raise DataFormatError(path, "predictions file not found")
    try:
        with np.load(path, allow_pickle=False) as npz:
            missing = [k for k in _KEYS if k not in npz.files]
            if missing:
                raise DataFormatError(path, f"not a predictions file: missing keys {', '.join(missing)}")
            arrays = {k: npz[k] for k in _KEYS}
            for k in _OPTIONAL_KEYS:
                if k in npz.files:
                    arrays[k] = npz[k]
            return arrays
    except DataFormatError:
        raise
    except (OSError, ValueError, EOFError, KeyError, MemoryError, zipfile.BadZipFile, zlib.error) as exc:
        raise DataFormatError(path, f"corrupt or truncated predictions file ({type(exc).__name__}: {exc})") from None


def _check(path: Path, ok: bool, problem: str) -> None:
    if not ok:
        raise DataFormatError(path, problem)


def _numeric(path: Path, arrays: dict[str, np.ndarray], key: str, ndim: int, cols: int | None = None) -> np.ndarray:
    a = arrays[key]
    _check(path, a.dtype.kind in "iuf", f"{key} must be numeric, got dtype {a.dtype}")
    _check(path, a.ndim == ndim and (cols is None or a.shape[1] == cols),
           f"{key} has shape {a.shape}, expected {'(N, %d)' % cols if cols else '(N,)'}")
    return a.astype(np.float64)


def load_predictions(path: str | Path) -> PredictionSet:
    """Read and validate a predictions file written by :func:`save_predictions`."""
    path = Path(path)
    a = _read_arrays(path)
    _check(path, a["format"].ndim == 0 and a["format"].dtype.kind == "U" and str(a["format"]) == FORMAT_NAME,
           f"format is not {FORMAT_NAME!r}")
    _check(path, a["version"].ndim == 0 and a["version"].dtype.kind in "iu" and int(a["version"]) == FORMAT_VERSION,
           f"unsupported version {a['version']!r} (this reader knows {FORMAT_VERSION})")
    ids = a["frame_ids"]
    _check(path, ids.ndim == 1 and ids.dtype.kind == "U", f"frame_ids must be (F,) strings, got {ids.dtype} {ids.shape}")
    f = len(ids)
    counts = {}
    for key in ("pred_counts", "gt_counts"):
        c = a[key]
        _check(path, c.dtype.kind in "iu" and c.shape == (f,), f"{key} must be (F,) = ({f},) integers, got {c.dtype} {c.shape}")
        _check(path, (c >= 0).all(), f"{key} has negative counts")
        counts[key] = c.astype(np.int64)
    pred_boxes = _numeric(path, a, "pred_boxes", 2, 7)
    pred_scores = _numeric(path, a, "pred_scores", 1)
    gt_boxes = _numeric(path, a, "gt_boxes", 2, 7)
    _check(path, len(pred_boxes) == len(pred_scores) == counts["pred_counts"].sum(),
           f"{len(pred_boxes)} pred_boxes, {len(pred_scores)} pred_scores, pred_counts sum to "
           f"{counts['pred_counts'].sum()}")
    _check(path, len(gt_boxes) == counts["gt_counts"].sum(),
           f"{len(gt_boxes)} gt_boxes but gt_counts sum to {counts['gt_counts'].sum()}")
    for key, arr in (("pred_boxes", pred_boxes), ("pred_scores", pred_scores), ("gt_boxes", gt_boxes)):
        _check(path, np.isfinite(arr).all(), f"{key} holds NaN or infinite values")
    for key, arr in (("pred_boxes", pred_boxes), ("gt_boxes", gt_boxes)):
        _check(path, (arr[:, 3:6] >= 0).all(), f"{key} has negative sizes")
    comm = {}
    if "num_nonzero" not in a:
        a["num_nonzero"] = np.full(f, np.nan)
    for key in ("num_elements", "num_bytes", "num_nonzero"):
        c = a[key]
        _check(path, c.dtype.kind in "iuf" and c.shape == (f,), f"{key} must be (F,) = ({f},) numbers, got {c.dtype} {c.shape}")
        c = c.astype(np.float64)
        _check(path, not (np.isinf(c).any() or (c < 0).any()), f"{key} has negative or infinite values")
        comm[key] = c
    _check(path, a["metadata"].ndim == 0 and a["metadata"].dtype.kind == "U", "metadata must be a JSON string")
    try:
        metadata = json.loads(str(a["metadata"]))
    except json.JSONDecodeError as exc:
        raise DataFormatError(path, f"metadata is not valid JSON: {exc}") from None
    _check(path, isinstance(metadata, dict), "metadata must be a JSON object")

    p_end, g_end = np.cumsum(counts["pred_counts"]), np.cumsum(counts["gt_counts"])
    frames = []
    for i in range(f):
        ps, gs = p_end[i] - counts["pred_counts"][i], g_end[i] - counts["gt_counts"][i]
        ne, nb, nz = comm["num_elements"][i], comm["num_bytes"][i], comm["num_nonzero"][i]
        frames.append(FramePredictions(
            frame_id=str(ids[i]),
            pred_boxes=pred_boxes[ps:p_end[i]],
            pred_scores=pred_scores[ps:p_end[i]],
            gt_boxes=gt_boxes[gs:g_end[i]],
            num_elements=None if math.isnan(ne) else float(ne),
            num_bytes=None if math.isnan(nb) else float(nb),
            num_nonzero=None if math.isnan(nz) else float(nz),
        ))
    return PredictionSet(frames=frames, metadata=metadata)
