"""Per-frame results -> AP and communication figures (:class:`~bm2cp.eval.evaluator.DetectionEvaluator`) and
-> the evaluator's predictions file.

Communication per frame is what all collaborators sent the ego in that frame: the sum over its messages of
``num_elements`` (values + indices) and ``num_bytes`` (the evaluator's definition, :mod:`bm2cp.eval.comm_volume`);
the mean of the feature values alone is reported next to it, and the evaluator's L0 figure
(``communication.log2_l0``: the non-zero feature values of the perception payload, the paper's Comm).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Sequence

import numpy as np

from bm2cp.eval.frames import FrameResult
from bm2cp.eval.comm_volume import log2_volume
from bm2cp.eval.evaluator import DetectionEvaluator, EvalResult, MatchedFrames
from bm2cp.eval.predictions import FramePredictions, save_predictions

if TYPE_CHECKING:  # the settings' type only: scoring needs its iou_thresholds and global_sort
    from bm2cp.engine.experiment import EvalConfig


@dataclass
class Scores:
    """An :class:`EvalResult` plus the engine's extra communication figure, and the per-frame matching it was
    computed from (what a bootstrap resamples, :mod:`bm2cp.eval.bootstrap`)."""

    result: EvalResult
    mean_value_elements: float | None
    matched: MatchedFrames | None = None

    def metrics(self) -> dict[str, float]:
        """Flat scalars for logs: ``ap@0.5``, ``recall@0.5``, ..., ``comm_log2``, ``comm_mean_elements``, ..."""
        out: dict[str, float] = {}
        for t in self.result.iou_thresholds:
            out[f"ap@{t:g}"] = float(self.result.ap[t])
            out[f"recall@{t:g}"] = float(self.result.recall[t])
        for key, value in (("comm_log2", self.result.comm_log2), ("comm_mean_elements", self.result.mean_elements),
                           ("comm_mean_bytes", self.result.mean_bytes),
                           ("comm_mean_value_elements", self.mean_value_elements),
                           ("comm_log2_l0", self.result.comm_log2_l0), ("comm_mean_nonzero", self.result.mean_nonzero)):
            if value is not None:
                out[key] = float(value)
        return out

    def to_dict(self) -> dict[str, Any]:
        d = self.result.to_dict()
        mv = self.mean_value_elements
        d["communication"]["mean_value_elements"] = mv
        d["communication"]["log2_value_elements"] = None if mv is None else log2_volume(mv)
        return d


def score_frames(frames: Sequence[FrameResult], cfg: EvalConfig) -> Scores:
    evaluator = DetectionEvaluator(iou_thresholds=tuple(cfg.iou_thresholds), global_sort=cfg.global_sort)
    for f in frames:
        evaluator.process(f.boxes, f.scores, f.gt_boxes, num_elements=f.num_elements, num_bytes=f.num_bytes,
                          num_nonzero=f.num_nonzero)
    mean_values = float(np.mean([f.num_value_elements for f in frames])) if frames else None
    return Scores(result=evaluator.evaluate(), mean_value_elements=mean_values, matched=evaluator.matched())


def frame_id(split: str, scenario: str, timestamp: int) -> str:
    """``split/scenario/timestamp``: the predictions file's name of a frame (before any ``/ego<id>``)."""
    return f"{split}/{scenario}/{timestamp:06d}"


def frame_ids(frames: Sequence[FrameResult], split: str) -> list[str]:
    """:func:`frame_id` of each frame, plus ``/ego<id>`` where a frame repeats."""
    base = [frame_id(split, f.scenario, f.timestamp) for f in frames]
    counts: dict[str, int] = {}
    for b in base:
        counts[b] = counts.get(b, 0) + 1
    return [b if counts[b] == 1 else f"{b}/ego{f.ego_id}" for b, f in zip(base, frames)]


def write_predictions(path: str | Path, frames: Sequence[FrameResult], *, split: str,
                      metadata: dict[str, Any]) -> None:
    """Save ``frames`` as the evaluator's predictions file (NPZ, atomic)."""
    ids = frame_ids(frames, split)
    save_predictions(path, [FramePredictions(frame_id=i, pred_boxes=f.boxes.astype(np.float64),
                                             pred_scores=f.scores.astype(np.float64),
                                             gt_boxes=f.gt_boxes.astype(np.float64),
                                             num_elements=float(f.num_elements), num_bytes=float(f.num_bytes),
                                             num_nonzero=float(f.num_nonzero), scene=f.scenario)
                            for i, f in zip(ids, frames)], metadata=metadata)

