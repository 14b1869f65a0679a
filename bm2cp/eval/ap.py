"""Detection matching and average precision, as the field's OPV2V / DAIR-V2X evaluation computes them.

Per frame (:func:`greedy_match`): detections are visited by descending score; each takes the remaining GT box
with the highest BEV IoU; if that IoU >= the threshold the detection is a true positive and the GT box is
removed, otherwise it is a false positive (and the GT box stays available). Over a data set
(:func:`average_precision`): detections of all frames are ranked (globally by score by default; optionally in
the older per-frame concatenation order), cumulative TP / FP give recall = TP / num_gt and
precision = TP / (TP + FP), and AP is the VOC all-point interpolated area under that curve (:func:`voc_ap`).
"""

from __future__ import annotations

import numpy as np


def score_order(scores: np.ndarray) -> np.ndarray:
    """Indices sorting ``scores`` descending; ties keep their input order (stable)."""
    return np.argsort(-np.asarray(scores, dtype=np.float64), kind="stable")


def greedy_match(ious: np.ndarray, scores: np.ndarray, iou_threshold: float) -> np.ndarray:
    """One frame's TP flags.

    Args:
        ious: (K, M) BEV IoU of the K detections with the M GT boxes.
        scores: (K,) detection scores.
        iou_threshold: minimum IoU of a true positive (inclusive).

    Returns:
        (K,) bool, True where detection k is a true positive, in the input order of the detections.
    """
    ious = np.asarray(ious, dtype=np.float64)
    k, m = ious.shape
    tp = np.zeros(k, dtype=bool)
    if k == 0 or m == 0:
        return tp
    available = np.ones(m, dtype=bool)
    # One iteration per detection (at most a few hundred per frame); each is a vector step over the GT boxes.
    for det in score_order(scores):
        row = np.where(available, ious[det], -np.inf)
        best = int(np.argmax(row))
        if row[best] >= iou_threshold:
            tp[det] = True
            available[best] = False
            if not available.any():
                break
    return tp


def voc_ap(recall: np.ndarray, precision: np.ndarray) -> float:
    """VOC all-point interpolated AP of a ranked list's cumulative recall and precision (same length)."""
    mrec = np.concatenate([[0.0], np.asarray(recall, dtype=np.float64), [1.0]])
    mpre = np.concatenate([[0.0], np.asarray(precision, dtype=np.float64), [0.0]])
    # Precision envelope: the best precision at any recall to the right.
    mpre = np.maximum.accumulate(mpre[::-1])[::-1]
    change = np.nonzero(mrec[1:] != mrec[:-1])[0] + 1
    return float(np.sum((mrec[change] - mrec[change - 1]) * mpre[change]))


def precision_recall(tp_ranked: np.ndarray, num_gt: int) -> tuple[np.ndarray, np.ndarray]:
    """Cumulative (recall, precision) along a ranked list of TP flags."""
    tp = np.asarray(tp_ranked, dtype=bool)
    ctp = np.cumsum(tp, dtype=np.float64)
    cfp = np.cumsum(~tp, dtype=np.float64)
    recall = ctp / num_gt if num_gt > 0 else np.zeros_like(ctp)
    precision = ctp / np.maximum(ctp + cfp, 1.0)
    return recall, precision


def average_precision(tp: np.ndarray, scores: np.ndarray, num_gt: int, *, global_sort: bool = True) -> float:
    """AP of all frames' detections.

    Args:
        tp: (D,) bool TP flags of every detection, frames concatenated in processing order, each frame's
            detections in descending score order (the order :class:`DetectionEvaluator` stores them).
        scores: (D,) their scores.
        num_gt: number of GT boxes over all frames.
        global_sort: rank all detections by score (stable, ties keep the concatenation order). False keeps the
            concatenation order, as the field's older code did; it ranks a low-score detection of an early frame
            above a high-score one of a later frame and typically moves AP by 10-20 points.

    Returns:
        AP in [0, 1]; NaN when ``num_gt == 0`` (recall is undefined).
    """
    tp = np.asarray(tp, dtype=bool)
    if num_gt <= 0:
        return float("nan")
    if global_sort:
        tp = tp[score_order(scores)]
    recall, precision = precision_recall(tp, num_gt)
    return voc_ap(recall, precision)
