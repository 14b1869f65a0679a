"""How well the detections that find a GT box localise it, split by who sees the box.

Recall at one IoU (:mod:`bm2cp.eval.visibility`) says whether a box is found; AP@0.7 also needs it placed
tightly. For every GT box, its *match* is the detection scoring above ``score_threshold`` with the highest BEV
IoU, if that IoU is at least ``min_iou``. A match's errors are measured in the GT box's own frame (x along
its heading, y to its left), so that a systematic offset (e.g. a warp half a cell off, or a box pulled
towards the sender) shows as a non-zero mean, and random imprecision as a large median at a zero mean.

All boxes are ``(x, y, z, l, w, h, yaw)`` in the ego frame (the evaluator's GT frame).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable

import numpy as np

from bm2cp.eval.visibility import GROUPS, BoxVisibility
from bm2cp.geometry.iou import bev_iou


@dataclass(frozen=True)
class BoxMatches:
    """Per GT box of one frame (M boxes): its match's IoU and errors; NaN where it has no match.

    Attributes:
        iou: (M,) BEV IoU of the match.
        offset: (M, 2) match centre minus GT centre in the GT box frame (m): along, across the heading.
        yaw_error_deg: (M,) heading difference modulo 180 degrees, in [0, 90] (the head's direction
            classifier picks the sign; the box IoU does not see it).
        size_error: (M, 2) match length and width minus the GT's (m).
    """

    iou: np.ndarray
    offset: np.ndarray
    yaw_error_deg: np.ndarray
    size_error: np.ndarray


def match_boxes(pred_boxes: np.ndarray, pred_scores: np.ndarray, gt_boxes: np.ndarray, *,
                score_threshold: float = 0.2, min_iou: float = 0.1) -> BoxMatches:
    """Each GT box's best-overlapping detection (not one-to-one: a diagnostic, not AP)."""
    gt = np.asarray(gt_boxes, dtype=np.float64).reshape(-1, 7)
    keep = np.asarray(pred_scores).reshape(-1) > score_threshold
    boxes = np.asarray(pred_boxes, dtype=np.float64).reshape(-1, 7)[keep]
    m = len(gt)
    iou = np.full(m, np.nan)
    offset = np.full((m, 2), np.nan)
    yaw = np.full(m, np.nan)
    size = np.full((m, 2), np.nan)
    if m == 0 or len(boxes) == 0:
        return BoxMatches(iou, offset, yaw, size)
    overlap = bev_iou(boxes, gt)  # (N, M)
    best = overlap.argmax(axis=0)
    found = overlap[best, np.arange(m)] >= min_iou
    match = boxes[best[found]]
    ref = gt[found]
    d = match[:, :2] - ref[:, :2]
    c, s = np.cos(ref[:, 6]), np.sin(ref[:, 6])
    iou[found] = overlap[best[found], np.flatnonzero(found)]
    offset[found] = np.stack([d[:, 0] * c + d[:, 1] * s, -d[:, 0] * s + d[:, 1] * c], axis=1)
    yaw[found] = np.degrees(np.abs((match[:, 6] - ref[:, 6] + np.pi / 2) % np.pi - np.pi / 2))
    size[found] = match[:, 3:5] - ref[:, 3:5]
    return BoxMatches(iou, offset, yaw, size)


@dataclass(frozen=True)
class GroupLocalization:
    """Summary of the matches of one visibility group (:data:`bm2cp.eval.visibility.GROUPS`)."""

    group: str
    gt: int
    matched: int
    median_iou: float
    tight_share: float  # share of the matches with IoU >= 0.7
    median_centre_error: float
    mean_offset: tuple[float, float]
    median_yaw_error_deg: float
    mean_size_error: tuple[float, float]


def group_localization(frames: Iterable[tuple[np.ndarray, np.ndarray, np.ndarray, BoxVisibility]], *,
                       score_threshold: float = 0.2, min_iou: float = 0.1,
                       min_points: int = 5) -> list[GroupLocalization]:
    """One :class:`GroupLocalization` per group over ``(pred_boxes, pred_scores, gt_boxes, visibility)``."""
    parts = [(match_boxes(boxes, scores, gt, score_threshold=score_threshold, min_iou=min_iou), vis.groups(min_points))
             for boxes, scores, gt, vis in frames]
    iou = np.concatenate([m.iou for m, _ in parts] + [np.zeros(0)])
    offset = np.concatenate([m.offset for m, _ in parts] + [np.zeros((0, 2))])
    yaw = np.concatenate([m.yaw_error_deg for m, _ in parts] + [np.zeros(0)])
    size = np.concatenate([m.size_error for m, _ in parts] + [np.zeros((0, 2))])
    groups = np.concatenate([g for _, g in parts] + [np.zeros(0, dtype=np.int64)])
    nan = float("nan")
    out = []
    for k, name in enumerate(GROUPS):
        ok = (groups == k) & ~np.isnan(iou)
        n = int(ok.sum())
        out.append(GroupLocalization(
            group=name, gt=int((groups == k).sum()), matched=n,
            median_iou=float(np.median(iou[ok])) if n else nan,
            tight_share=float(np.mean(iou[ok] >= 0.7)) if n else nan,
            median_centre_error=float(np.median(np.hypot(offset[ok, 0], offset[ok, 1]))) if n else nan,
            mean_offset=(float(offset[ok, 0].mean()), float(offset[ok, 1].mean())) if n else (nan, nan),
            median_yaw_error_deg=float(np.median(yaw[ok])) if n else nan,
            mean_size_error=(float(size[ok, 0].mean()), float(size[ok, 1].mean())) if n else (nan, nan)))
    return out


def localization_header() -> str:
    cols = ("group", "GT", "matched", "median IoU", "IoU >= 0.7 (of matched)", "median centre error (m)",
            "mean offset along / across (m)", "median yaw error (deg)", "mean size error l / w (m)")
    return "| predictions | " + " | ".join(cols) + " |\n|---|" + "---|" * len(cols)


def localization_rows(name: str, groups: list[GroupLocalization]) -> list[str]:
    """Markdown rows, one per group with at least one GT box."""
    rows = []
    for g in groups:
        if g.gt == 0:
            continue
        rows.append(f"| {name} | {g.group} | {g.gt} | {g.matched} | {g.median_iou:.3f} | {100 * g.tight_share:.1f} % "
                    f"| {g.median_centre_error:.3f} | {g.mean_offset[0]:+.3f} / {g.mean_offset[1]:+.3f} | "
                    f"{g.median_yaw_error_deg:.2f} | {g.mean_size_error[0]:+.3f} / {g.mean_size_error[1]:+.3f} |")
    return rows
