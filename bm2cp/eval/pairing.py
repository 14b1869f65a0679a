"""Two predictions files on the same frames, paired frame by frame for a paired comparison
(:func:`bm2cp.eval.bootstrap.ap_difference`).

Two files are comparable when they hold the same frame ids and, frame by frame, the same GT boxes (same count,
values equal to within :data:`GT_TOLERANCE`): the same evaluation set, whatever the order of the frames. Their
scenes must group the frames alike; the units resampled are the better-documented of the two files' (stored
scenes, else scenes read from frame ids, else frames; :mod:`bm2cp.eval.scenes`). Every mismatch raises
:class:`~bm2cp.errors.DataFormatError` naming the second file, the first file and the first frame that differs.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from bm2cp.errors import DataFormatError
from bm2cp.eval.predictions import FramePredictions, PredictionSet
from bm2cp.eval.scenes import FROM_FRAME_IDS, NONE, STORED, Units, prediction_units, same_partition

#: GT boxes are written from the same dataset as float32 then float64: identical for the same frames. The
#: tolerance (metres, radians) only forgives float noise of another writer, far below any box difference.
GT_TOLERANCE = 1e-5
_PREFERENCE = {STORED: 0, FROM_FRAME_IDS: 1, NONE: 2}


@dataclass(frozen=True, kw_only=True)
class PairedFrames:
    """Both files' frames in the first file's order, and the units a paired bootstrap resamples.

    Attributes:
        a, b: the frames of the first and of the second file, frame i of ``a`` and of ``b`` being one frame.
        units: per frame (in that order), its unit.
    """

    a: list[FramePredictions]
    b: list[FramePredictions]
    units: Units


def _first(ids: list[str]) -> str:
    return repr(ids[0][:80])


def _same_gt(path_a: Path, path_b: Path, fa: FramePredictions, fb: FramePredictions) -> None:
    ga, gb = np.asarray(fa.gt_boxes, dtype=np.float64), np.asarray(fb.gt_boxes, dtype=np.float64)
    if ga.shape != gb.shape:
        raise DataFormatError(path_b, f"frame {fa.frame_id[:80]!r} has {len(gb)} GT boxes, but {len(ga)} in "
                                      f"{path_a}: not the same evaluation set")
    if ga.size and not np.allclose(ga, gb, rtol=0.0, atol=GT_TOLERANCE):
        worst = float(np.max(np.abs(ga - gb)))
        raise DataFormatError(path_b, f"frame {fa.frame_id[:80]!r}: GT boxes differ from {path_a}'s (by up to "
                                      f"{worst:.3g}): not the same evaluation set")


def pair_predictions(a: PredictionSet, b: PredictionSet, *, path_a: str | Path, path_b: str | Path) -> PairedFrames:
    """Pair the frames of ``a`` (read from ``path_a``) and ``b`` (from ``path_b``) by frame id, checking that they
    are the same frames with the same GT and scenes (see the module docstring). Raises DataFormatError."""
    path_a, path_b = Path(path_a), Path(path_b)
    by_id = {f.frame_id: f for f in b.frames}
    ids_a = [f.frame_id for f in a.frames]
    known = set(ids_a)
    only_b = [f.frame_id for f in b.frames if f.frame_id not in known]
    only_a = [i for i in ids_a if i not in by_id]
    if only_a or only_b:
        parts = []
        if only_b:
            parts.append(f"{len(only_b)} of its {len(b.frames)} frames are not there (first {_first(only_b)})")
        if only_a:
            parts.append(f"it lacks {len(only_a)} of the {len(a.frames)} frames there (first {_first(only_a)})")
        raise DataFormatError(path_b, f"not the same frames as {path_a}: {'; '.join(parts)}")
    frames_b = [by_id[i] for i in ids_a]
    for fa, fb in zip(a.frames, frames_b):
        _same_gt(path_a, path_b, fa, fb)
    ua, ub = prediction_units(frames=a.frames), prediction_units(frames=frames_b)
    if ua.kind == ub.kind == "scene" and not same_partition(ua, ub):
        raise DataFormatError(path_b, f"groups the frames into {ub.count} scenes ({ub.source}), {path_a} into "
                                      f"{ua.count} ({ua.source}) that differ: not the same evaluation set")
    units = min((ua, ub), key=lambda u: _PREFERENCE[u.source])
    return PairedFrames(a=list(a.frames), b=frames_b, units=units)
