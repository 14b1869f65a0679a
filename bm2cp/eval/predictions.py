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
    scene_ids     (F,)    str      the frame's scene (scenario), "" = unknown; optional (files written
                                   before it have none): the unit a bootstrap resamples (bm2cp.eval.scenes)
    metadata      ()      str      a JSON object (model, dataset, split, ...)

Only plain numeric and unicode arrays are stored. Loading never unpickles, checks every size from the zip
directory and the array headers before decompressing (:mod:`bm2cp.eval.npz`), and any missing, corrupt,
truncated, inconsistent or implausible file raises :class:`~bm2cp.errors.DataFormatError`.
"""

from __future__ import annotations

import io
import json
import math
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from bm2cp.data.io import atomic_write_bytes
from bm2cp.errors import DataFormatError
from bm2cp.eval.npz import NpyHeader, read_npz, shape_text
from bm2cp.geometry.boxes import as_boxes, as_numpy

FORMAT_NAME = "bm2cp-predictions"
FORMAT_VERSION = 1
_KEYS = ("format", "version", "frame_ids", "pred_counts", "pred_boxes", "pred_scores", "gt_counts", "gt_boxes",
         "num_elements", "num_bytes", "metadata")
_OPTIONAL_KEYS = ("num_nonzero", "scene_ids")


@dataclass(kw_only=True)
class FramePredictions:
    """One frame's detections and GT, all in the frame's evaluation frame (ego LiDAR).

    Attributes:
        frame_id: a unique name of the frame.
        pred_boxes: (K, 7) float64; pred_scores: (K,) float64; gt_boxes: (M, 7) float64.
        num_elements, num_bytes: what collaborators sent to the ego in this frame (None = not measured).
        num_nonzero: the non-zero feature values (L0) among them (None = not measured).
        scene: the scene (scenario) the frame belongs to (None = unknown).
    """

    frame_id: str
    pred_boxes: np.ndarray
    pred_scores: np.ndarray
    gt_boxes: np.ndarray
    num_elements: float | None = None
    num_bytes: float | None = None
    num_nonzero: float | None = None
    scene: str | None = None


@dataclass(kw_only=True)
class PredictionSet:
    """A loaded predictions file: its frames in stored order and its metadata."""

    frames: list[FramePredictions]
    metadata: dict[str, Any] = field(default_factory=dict)


def _optional(value: float | None) -> float:
    return float("nan") if value is None else float(value)


def _not_utf8(text: str) -> bool:
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:  # a lone surrogate
        return True
    return False


def save_predictions(path: str | Path, frames: Sequence[FramePredictions], *,
                     metadata: dict[str, Any] | None = None) -> None:
    """Write ``frames`` to ``path`` (NPZ, compressed, atomic). Frame ids must be unique, frame ids and scenes
    valid Unicode without NUL; ``metadata`` must be JSON-serialisable without NaN or infinity. Raises ValueError
    otherwise."""
    pred = [as_boxes(f.pred_boxes, "pred_boxes") for f in frames]
    scores = [as_numpy(f.pred_scores).reshape(-1) for f in frames]
    gt = [as_boxes(f.gt_boxes, "gt_boxes") for f in frames]
    for f, b, s in zip(frames, pred, scores):
        if len(b) != len(s):
            raise ValueError(f"frame {f.frame_id!r}: {len(b)} boxes but {len(s)} scores")
    ids = [str(f.frame_id) for f in frames]
    if len(set(ids)) != len(ids):
        raise ValueError("frame ids must be unique")
    for i in ids:  # what load_predictions refuses; numpy's fixed-width strings also drop trailing NULs
        if "\x00" in i or _not_utf8(i):
            raise ValueError(f"frame id {i[:80]!r} holds a NUL or is not valid Unicode")
    scenes = ["" if f.scene is None else str(f.scene) for f in frames]  # "" = unknown
    for i in scenes:
        if "\x00" in i or _not_utf8(i):
            raise ValueError(f"scene {i[:80]!r} holds a NUL or is not valid Unicode")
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
        "scene_ids": np.array(scenes, dtype=str) if scenes else np.zeros(0, dtype="<U1"),
        "metadata": np.array(json.dumps(metadata or {}, sort_keys=True, allow_nan=False)),
    }
    buffer = io.BytesIO()
    np.savez_compressed(buffer, **arrays)
    atomic_write_bytes(Path(path), buffer.getvalue())


# dtype kinds and shape of each array; F frames, D detections and G GT boxes must agree between arrays.
_LAYOUT: dict[str, tuple[str, tuple[int | str, ...]]] = {
    "format": ("U", ()), "version": ("iu", ()), "frame_ids": ("U", ("F",)),
    "pred_counts": ("iu", ("F",)), "pred_boxes": ("iuf", ("D", 7)), "pred_scores": ("iuf", ("D",)),
    "gt_counts": ("iu", ("F",)), "gt_boxes": ("iuf", ("G", 7)),
    "num_elements": ("iuf", ("F",)), "num_bytes": ("iuf", ("F",)), "num_nonzero": ("iuf", ("F",)),
    "scene_ids": ("U", ("F",)), "metadata": ("U", ()),
}
_KIND_WORDS = {"U": "a unicode string", "iu": "integers", "iuf": "numbers"}
# A test split (OPV2V 2,170 frames, DAIR-V2X-C ~1,800) even at 1,000 detections per frame is ~140 MB of arrays.
MAX_FILE_BYTES = 1 << 28
# The metadata is the evaluation setting (model, dataset, split, ...): a few hundred characters, 2-3 levels
# deep; `score --out` writes it again, and the YAML / JSON writers recurse per level (500 levels overflow).
_MAX_METADATA_CHARS = 1 << 20
_MAX_METADATA_DEPTH = 32
# Plausibility bounds of box values (metres, radians). No sensor of OPV2V / DAIR-V2X-C sees beyond a few hundred
# metres (OPV2V's LiDAR range is 120 m) and the longest vehicles are ~25 m; yaw is written in [-pi, pi]. Values
# beyond these are garbage, and they keep the BEV polygon arithmetic of the IoU far from float64 overflow.
_MAX_CENTRE = 1e5
_MAX_SIZE = 1e3
_MAX_YAW = 1e3


def _check(path: Path, ok: bool, problem: str) -> None:
    if not ok:
        raise DataFormatError(path, problem)


def _check_layout(path: Path, headers: dict[str, NpyHeader]) -> None:
    """dtype kinds and shapes from the arrays' headers, before any data is read."""
    sizes: dict[str, tuple[int, str]] = {}
    for key, header in headers.items():
        kinds, pattern = _LAYOUT[key]
        _check(path, header.dtype.kind in kinds, f"{key} must hold {_KIND_WORDS[kinds]}, got dtype {header.dtype}")
        want = "(" + ", ".join(str(p) for p in pattern) + ("," if len(pattern) == 1 else "") + ")"
        _check(path, len(header.shape) == len(pattern)
               and all(isinstance(p, str) or p == n for p, n in zip(pattern, header.shape)),
               f"{key} has {shape_text(header.shape)}, expected {want}")
        for p, n in zip(pattern, header.shape):
            if isinstance(p, str):
                first_n, first_key = sizes.setdefault(p, (n, key))
                _check(path, n == first_n, f"{key} has {shape_text(header.shape)}: {p} = {n}, but {first_key} "
                                           f"has {p} = {first_n}")
    chars = headers["metadata"].dtype.itemsize // 4
    _check(path, chars <= _MAX_METADATA_CHARS, f"metadata is {chars} characters long (at most {_MAX_METADATA_CHARS})")


def _counts(path: Path, key: str, counts: np.ndarray, rows: int, rows_key: str) -> np.ndarray:
    """Per-frame row counts, checked to be non-negative and to sum exactly to ``rows`` (without overflow)."""
    if counts.size:
        _check(path, counts.min() >= 0, f"{key} has negative counts")
        _check(path, counts.max() <= rows, f"{key} holds a count of {int(counts.max())}, above the {rows} "
                                           f"rows of {rows_key}")
    # Every term is now in [0, rows] and F, rows <= MAX_FILE_BYTES / 8, so the int64 sum cannot wrap.
    counts = counts.astype(np.int64)
    total = int(counts.sum())
    _check(path, total == rows, f"{key} sum to {total}, but {rows_key} has {rows} rows")
    return counts


def _depth(value: Any) -> int:
    deepest, stack = 0, [(value, 1)]
    while stack:
        v, d = stack.pop()
        deepest = max(deepest, d)
        if d <= _MAX_METADATA_DEPTH:
            children = v.values() if isinstance(v, dict) else v if isinstance(v, list) else ()
            stack.extend((c, d + 1) for c in children)
    return deepest


def _reject_constant(name: str) -> float:
    raise ValueError(f"{name} is not a JSON number")


def _finite_float(text: str) -> float:
    value = float(text)
    if not math.isfinite(value):
        raise ValueError(f"{text[:40]} overflows a float")
    return value


def _metadata(path: Path, text: str) -> dict[str, Any]:
    """The metadata JSON: an object of standard JSON (no NaN / Infinity), nested at most 32 deep, all UTF-8."""
    try:
        metadata = json.loads(text, parse_constant=_reject_constant, parse_float=_finite_float)
    except (ValueError, RecursionError) as exc:  # JSONDecodeError, NaN, 1e400, a 5,000-digit integer, nesting
        raise DataFormatError(path, f"metadata is not valid JSON: {str(exc)[:120]}") from None
    _check(path, isinstance(metadata, dict), f"metadata must be a JSON object, got {type(metadata).__name__}")
    _check(path, _depth(metadata) <= _MAX_METADATA_DEPTH, f"metadata nests deeper than {_MAX_METADATA_DEPTH}")
    try:
        json.dumps(metadata, ensure_ascii=False).encode("utf-8")
    except UnicodeEncodeError:  # a "\ud800" escape: a lone surrogate no result file can hold
        raise DataFormatError(path, "metadata holds a string that is not valid Unicode") from None
    return metadata


def _boxes(path: Path, key: str, boxes: np.ndarray) -> np.ndarray:
    boxes = boxes.astype(np.float64)
    _check(path, np.isfinite(boxes).all(), f"{key} holds NaN or infinite values")
    _check(path, (np.abs(boxes[:, :3]) <= _MAX_CENTRE).all(), f"{key} has a centre beyond {_MAX_CENTRE:g} m")
    _check(path, (boxes[:, 3:6] >= 0).all(), f"{key} has negative sizes")
    _check(path, (boxes[:, 3:6] <= _MAX_SIZE).all(), f"{key} has a size above {_MAX_SIZE:g} m")
    _check(path, (np.abs(boxes[:, 6]) <= _MAX_YAW).all(), f"{key} has a yaw beyond {_MAX_YAW:g} rad")
    return boxes


def load_predictions(path: str | Path) -> PredictionSet:
    """Read and validate a predictions file written by :func:`save_predictions`.

    Raises DataFormatError naming the file, the array and the problem; sizes are checked from the zip directory
    and the array headers before any data is decompressed (see :mod:`bm2cp.eval.npz`).
    """
    path = Path(path)
    if not path.exists():
        raise DataFormatError(path, "predictions file not found")
    try:
        a = read_npz(path, required=_KEYS, optional=_OPTIONAL_KEYS, max_bytes=MAX_FILE_BYTES,
                     check=lambda headers: _check_layout(path, headers))
    except DataFormatError as exc:
        if exc.problem.startswith("missing keys"):
            raise DataFormatError(path, f"not a predictions file: {exc.problem}") from None
        raise
    _check(path, str(a["format"]) == FORMAT_NAME, f"format is not {FORMAT_NAME!r}")
    version = int(a["version"])
    _check(path, version == FORMAT_VERSION, f"unsupported version {version} (this reader knows {FORMAT_VERSION})")
    ids = [str(i) for i in a["frame_ids"]]
    if len(set(ids)) != len(ids):
        twice = next(i for i, n in Counter(ids).items() if n > 1)
        raise DataFormatError(path, f"frame_ids holds {twice[:80]!r} more than once (frame ids must be unique)")
    pred_boxes = _boxes(path, "pred_boxes", a["pred_boxes"])
    gt_boxes = _boxes(path, "gt_boxes", a["gt_boxes"])
    pred_scores = a["pred_scores"].astype(np.float64)
    _check(path, np.isfinite(pred_scores).all(), "pred_scores holds NaN or infinite values")
    pred_counts = _counts(path, "pred_counts", a["pred_counts"], len(pred_boxes), "pred_boxes")
    gt_counts = _counts(path, "gt_counts", a["gt_counts"], len(gt_boxes), "gt_boxes")
    comm = {}
    for key in ("num_elements", "num_bytes", "num_nonzero"):
        c = a[key].astype(np.float64) if key in a else np.full(len(ids), np.nan)
        _check(path, not (np.isinf(c).any() or (c < 0).any()), f"{key} has negative or infinite values")
        comm[key] = [None if math.isnan(v) else v for v in c.tolist()]  # NaN = not measured
    scenes = [str(s) or None for s in a["scene_ids"]] if "scene_ids" in a else [None] * len(ids)
    metadata = _metadata(path, str(a["metadata"]))

    p_end, g_end = np.cumsum(pred_counts).tolist(), np.cumsum(gt_counts).tolist()
    frames = []
    for i, frame_id in enumerate(ids):
        ps, gs = p_end[i] - int(pred_counts[i]), g_end[i] - int(gt_counts[i])
        frames.append(FramePredictions(
            frame_id=frame_id,
            pred_boxes=pred_boxes[ps:p_end[i]],
            pred_scores=pred_scores[ps:p_end[i]],
            gt_boxes=gt_boxes[gs:g_end[i]],
            num_elements=comm["num_elements"][i],
            num_bytes=comm["num_bytes"][i],
            num_nonzero=comm["num_nonzero"][i],
            scene=scenes[i],
        ))
    return PredictionSet(frames=frames, metadata=metadata)
