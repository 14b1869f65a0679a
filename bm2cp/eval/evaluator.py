"""Accumulates per-frame detections and GT and computes AP at several BEV IoU thresholds plus communication
statistics. Boxes of a frame must all be in one frame of reference (the ego LiDAR frame in this project),
already filtered to the evaluation range (GT: all corners inside; predictions: after NMS, see
:func:`bm2cp.geometry.boxes.boxes_in_range`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Iterable

import numpy as np

from bm2cp.eval.ap import average_precision, greedy_match, score_order
from bm2cp.eval.comm_volume import log2_volume
from bm2cp.geometry.boxes import as_boxes, as_numpy
from bm2cp.geometry.iou import bev_iou

DEFAULT_IOU_THRESHOLDS = (0.3, 0.5, 0.7)


@dataclass(frozen=True, kw_only=True)
class EvalResult:
    """What :meth:`DetectionEvaluator.evaluate` returns.

    Attributes:
        iou_thresholds: the BEV IoU thresholds, in the order given.
        ap: threshold -> AP in [0, 1] (NaN when there is no GT box at all).
        recall: threshold -> recall of all detections, TP / num_gt (NaN without GT).
        true_positives: threshold -> number of TP detections.
        global_sort: True when detections were ranked globally by score, False for per-frame concatenation order.
        num_frames: frames processed.
        num_gt: GT boxes over all frames.
        num_detections: detections over all frames.
        comm_frames: frames that reported a communication volume.
        mean_elements: mean over those frames of the elements sent to the ego per frame (None if none reported).
        mean_bytes: the same in bytes (None if no frame reported bytes).
        comm_log2: ``log2_volume(mean_elements)``: every transmitted number, values and indices (None if no
            frame reported).
        mean_nonzero: mean over the frames that reported it of the non-zero values sent to the ego (L0).
        comm_log2_l0: ``log2_volume(mean_nonzero)``, the paper's Comm column (Sec. 4.1, ``log2 |F|_0``); None
            if no frame reported a non-zero count.
    """

    iou_thresholds: tuple[float, ...]
    ap: dict[float, float]
    recall: dict[float, float]
    true_positives: dict[float, int]
    global_sort: bool
    num_frames: int
    num_gt: int
    num_detections: int
    comm_frames: int
    mean_elements: float | None
    mean_bytes: float | None
    comm_log2: float | None
    mean_nonzero: float | None = None
    comm_log2_l0: float | None = None

    def to_dict(self) -> dict[str, Any]:
        """Plain dict for YAML/JSON: thresholds as strings ("0.5"), NaN as None."""

        def clean(v: float) -> float | None:
            return None if v is None or (isinstance(v, float) and math.isnan(v)) else float(v)

        return {
            "iou_thresholds": [float(t) for t in self.iou_thresholds],
            "ap": {f"{t:g}": clean(self.ap[t]) for t in self.iou_thresholds},
            "recall": {f"{t:g}": clean(self.recall[t]) for t in self.iou_thresholds},
            "true_positives": {f"{t:g}": int(self.true_positives[t]) for t in self.iou_thresholds},
            "sort_order": "global" if self.global_sort else "per_frame",
            "num_frames": self.num_frames,
            "num_gt": self.num_gt,
            "num_detections": self.num_detections,
            "communication": {
                "frames": self.comm_frames,
                "mean_elements": clean(self.mean_elements),
                "mean_bytes": clean(self.mean_bytes),
                "log2_volume": clean(self.comm_log2),
                "mean_nonzero": clean(self.mean_nonzero),
                "log2_l0": clean(self.comm_log2_l0),
            },
        }


@dataclass(frozen=True, kw_only=True)
class MatchedFrames:
    """Every processed frame's matching, what AP is computed from (and all a resample of frames needs, since a
    frame's matching does not depend on the other frames).

    Attributes:
        iou_thresholds: the BEV IoU thresholds, in the order given.
        global_sort: the evaluator's ranking (True: global score order; False: per-frame concatenation order).
        scores: per frame in processing order, (K,) float64 detection scores in descending order.
        tp: threshold -> per frame, (K,) bool TP flags aligned with ``scores``.
        num_gt: (F,) int64 GT boxes per frame.
    """

    iou_thresholds: tuple[float, ...]
    global_sort: bool
    scores: tuple[np.ndarray, ...]
    tp: dict[float, tuple[np.ndarray, ...]]
    num_gt: np.ndarray


class DetectionEvaluator:
    """reset() / process(frame...) / evaluate() accumulator of TP flags per IoU threshold.

    Args:
        iou_thresholds: BEV IoU thresholds of a true positive (inclusive), each in (0, 1].
        global_sort: rank detections globally by score (default) or keep the older per-frame order.
    """

    def __init__(self, *, iou_thresholds: tuple[float, ...] = DEFAULT_IOU_THRESHOLDS, global_sort: bool = True) -> None:
        thresholds = tuple(float(t) for t in iou_thresholds)
        if not thresholds or any(not (0.0 < t <= 1.0) for t in thresholds):
            raise ValueError(f"IoU thresholds must be in (0, 1], got {iou_thresholds!r}")
        if len(set(thresholds)) != len(thresholds):
            raise ValueError(f"IoU thresholds must be distinct, got {iou_thresholds!r}")
        self.iou_thresholds = thresholds
        self.global_sort = bool(global_sort)
        self.reset()

    def reset(self) -> None:
        """Forget every processed frame."""
        self._scores: list[np.ndarray] = []
        self._tp: dict[float, list[np.ndarray]] = {t: [] for t in self.iou_thresholds}
        self._num_gt = 0
        self._gt_counts: list[int] = []
        self._num_frames = 0
        self._elements: list[float] = []
        self._bytes: list[float] = []
        self._nonzero: list[float] = []

    def process(self, pred_boxes: Any, pred_scores: Any, gt_boxes: Any, *,
                num_elements: float | None = None, num_bytes: float | None = None,
                num_nonzero: float | None = None) -> None:
        """Add one frame.

        Args:
            pred_boxes: (K, 7) detections (numpy or torch), pred_scores: (K,), gt_boxes: (M, 7), same frame.
            num_elements: elements all collaborators sent to the ego in this frame (None = not measured).
            num_bytes: the same in bytes.
            num_nonzero: the non-zero feature values (L0) among them, the paper's count.
        """
        boxes = as_boxes(pred_boxes, "pred_boxes")
        scores = as_numpy(pred_scores).reshape(-1)
        gt = as_boxes(gt_boxes, "gt_boxes")
        if len(scores) != len(boxes):
            raise ValueError(f"{len(boxes)} predicted boxes but {len(scores)} scores")
        if not np.isfinite(scores).all():
            raise ValueError("pred_scores holds NaN or infinite values")
        for name, value in (("num_elements", num_elements), ("num_bytes", num_bytes),
                            ("num_nonzero", num_nonzero)):
            if value is not None and (not math.isfinite(float(value)) or float(value) < 0):
                raise ValueError(f"{name} must be a finite count >= 0, got {value!r}")
        order = score_order(scores)
        boxes, scores = boxes[order], scores[order]
        ious = bev_iou(boxes, gt)
        for t in self.iou_thresholds:
            self._tp[t].append(greedy_match(ious, scores, t))
        self._scores.append(scores)
        self._num_gt += len(gt)
        self._gt_counts.append(len(gt))
        self._num_frames += 1
        if num_elements is not None:
            self._elements.append(float(num_elements))
        if num_bytes is not None:
            self._bytes.append(float(num_bytes))
        if num_nonzero is not None:
            self._nonzero.append(float(num_nonzero))

    def matched(self) -> MatchedFrames:
        """The per-frame scores, TP flags and GT counts of everything processed since the last reset()."""
        return MatchedFrames(iou_thresholds=self.iou_thresholds, global_sort=self.global_sort,
                             scores=tuple(self._scores), tp={t: tuple(self._tp[t]) for t in self.iou_thresholds},
                             num_gt=np.array(self._gt_counts, dtype=np.int64))

    def evaluate(self) -> EvalResult:
        """AP per threshold and statistics of everything processed since the last reset()."""
        scores = np.concatenate(self._scores) if self._scores else np.zeros(0)
        ap, recall, tps = {}, {}, {}
        for t in self.iou_thresholds:
            tp = np.concatenate(self._tp[t]) if self._tp[t] else np.zeros(0, dtype=bool)
            ap[t] = average_precision(tp, scores, self._num_gt, global_sort=self.global_sort)
            tps[t] = int(tp.sum())
            recall[t] = tps[t] / self._num_gt if self._num_gt else float("nan")
        mean_elements = float(np.mean(self._elements)) if self._elements else None
        mean_nonzero = float(np.mean(self._nonzero)) if self._nonzero else None
        return EvalResult(
            iou_thresholds=self.iou_thresholds,
            ap=ap,
            recall=recall,
            true_positives=tps,
            global_sort=self.global_sort,
            num_frames=self._num_frames,
            num_gt=self._num_gt,
            num_detections=int(len(scores)),
            comm_frames=len(self._elements),
            mean_elements=mean_elements,
            mean_bytes=float(np.mean(self._bytes)) if self._bytes else None,
            comm_log2=log2_volume(mean_elements) if mean_elements is not None else None,
            mean_nonzero=mean_nonzero,
            comm_log2_l0=log2_volume(mean_nonzero) if mean_nonzero is not None else None,
        )


def process_frames(frames: Iterable[Any], *, iou_thresholds: tuple[float, ...] = DEFAULT_IOU_THRESHOLDS,
                   global_sort: bool = True) -> DetectionEvaluator:
    """A :class:`DetectionEvaluator` that has processed frames with ``pred_boxes``, ``pred_scores``,
    ``gt_boxes``, ``num_elements``, ``num_bytes``, ``num_nonzero`` attributes (e.g.
    :class:`bm2cp.eval.predictions.FramePredictions`), in the given order."""
    evaluator = DetectionEvaluator(iou_thresholds=iou_thresholds, global_sort=global_sort)
    for f in frames:
        evaluator.process(f.pred_boxes, f.pred_scores, f.gt_boxes, num_elements=f.num_elements,
                          num_bytes=f.num_bytes, num_nonzero=f.num_nonzero)
    return evaluator


def evaluate_frames(frames: Iterable[Any], *, iou_thresholds: tuple[float, ...] = DEFAULT_IOU_THRESHOLDS,
                    global_sort: bool = True) -> EvalResult:
    """The :class:`EvalResult` of frames as :func:`process_frames` takes them."""
    return process_frames(frames, iou_thresholds=iou_thresholds, global_sort=global_sort).evaluate()
