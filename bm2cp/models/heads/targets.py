"""Anchor target assignment (SECOND / PointPillars matcher) with axis-aligned BEV IoU.

An anchor is positive when its IoU with some GT is > ``pos_iou`` (0.6), or when it is (one of, on ties) the
best anchor of a GT with non-zero IoU; negative when its best IoU is < ``neg_iou`` (0.45) and it is not
positive; otherwise ignored. IoU is GEOMETRY's :func:`aligned_bev_iou` (standup rectangles), as the field does.
Direction targets: bin ``floor(limit_period(yaw_gt - dir_offset, 0, 2 pi) / pi)`` of 2 bins.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch

from bm2cp.geometry.boxes import limit_period
from bm2cp.geometry.iou import aligned_bev_iou
from bm2cp.models.heads.anchors import encode_boxes

POSITIVE, NEGATIVE, IGNORE = 1, 0, -1


@dataclass
class AnchorTargets:
    """Targets of L anchors for one sample.

    Attributes:
        labels: (L,) int64 ``POSITIVE`` 1 / ``NEGATIVE`` 0 / ``IGNORE`` -1.
        box_targets: (L, 7) residuals of the matched GT (zeros where not positive).
        dir_targets: (L,) int64 direction bin of the matched GT (0 where not positive).
        matched: (L,) int64 index of the matched GT (-1 where not positive).
    """

    labels: torch.Tensor
    box_targets: torch.Tensor
    dir_targets: torch.Tensor
    matched: torch.Tensor


def assign_targets(
    anchors: torch.Tensor,
    gt_boxes: torch.Tensor,
    *,
    pos_iou: float = 0.6,
    neg_iou: float = 0.45,
    dir_offset: float = math.pi / 4,
) -> AnchorTargets:
    """Targets of (L, 7) anchors against (M, 7) GT boxes (same frame); M may be 0 (all anchors negative)."""
    n_anchor = anchors.shape[0]
    device = anchors.device
    labels = torch.full((n_anchor,), NEGATIVE, dtype=torch.long, device=device)
    box_targets = anchors.new_zeros((n_anchor, 7))
    dir_targets = torch.zeros(n_anchor, dtype=torch.long, device=device)
    matched = torch.full((n_anchor,), -1, dtype=torch.long, device=device)
    if gt_boxes.shape[0] == 0:
        return AnchorTargets(labels, box_targets, dir_targets, matched)
    gt = gt_boxes.to(anchors.dtype)
    iou = aligned_bev_iou(anchors, gt)  # (L, M)
    best_iou, best_gt = iou.max(dim=1)
    gt_best = iou.max(dim=0).values  # (M,)
    forced = (iou == gt_best[None, :]) & (gt_best[None, :] > 0)  # each GT's best anchor(s)
    is_forced = forced.any(dim=1)
    forced_gt = torch.argmax(forced.to(torch.int8), dim=1)
    pos = (best_iou > pos_iou) | is_forced
    match = torch.where(best_iou > pos_iou, best_gt, forced_gt)
    labels[(best_iou >= neg_iou) & ~pos] = IGNORE
    labels[pos] = POSITIVE
    matched[pos] = match[pos]
    g = gt[match[pos]]
    box_targets[pos] = encode_boxes(g, anchors[pos])
    rot = limit_period(g[:, 6] - dir_offset, 0.0, 2 * math.pi)
    dir_targets[pos] = torch.floor(rot / math.pi).long().clamp(0, 1)
    return AnchorTargets(labels, box_targets, dir_targets, matched)
