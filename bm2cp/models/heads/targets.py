"""Anchor target assignment (SECOND / PointPillars matcher) with axis-aligned BEV IoU.

An anchor is positive when its IoU with some GT is > ``pos_iou`` (0.6), or when it is (one of, on ties) the
best anchor of a GT with non-zero IoU; negative when its best IoU is < ``neg_iou`` (0.45) and it is not
positive; otherwise ignored. IoU is :func:`bm2cp.geometry.iou.aligned_bev_iou` (standup rectangles), as the
field does.
Direction targets: bin ``floor(limit_period(yaw_gt - dir_offset, 0, 2 pi) / pi)`` of 2 bins.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import torch

from bm2cp.geometry.boxes import limit_period
from bm2cp.geometry.iou import aligned_bev_iou, standup_rectangles
from bm2cp.models.heads.anchors import encode_boxes

POSITIVE, NEGATIVE, IGNORE = 1, 0, -1


@dataclass
class AnchorTargets:
    """Targets of L anchors for one sample, or for B samples with a leading (B,) dimension on every field.

    Attributes:
        labels: (L,) int64 ``POSITIVE`` 1 / ``NEGATIVE`` 0 / ``IGNORE`` -1.
        box_targets: (L, 7) residuals of the matched GT (zeros where not positive).
        dir_targets: (L,) int64 direction bin of the matched GT (0 where not positive).
        matched: (L,) int64 index of the matched GT in its sample (-1 where not positive).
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
    t = assign_targets_batch(anchors, [gt_boxes], pos_iou=pos_iou, neg_iou=neg_iou, dir_offset=dir_offset)
    return AnchorTargets(t.labels[0], t.box_targets[0], t.dir_targets[0], t.matched[0])


def assign_targets_batch(
    anchors: torch.Tensor,
    gt_boxes: Sequence[torch.Tensor],
    *,
    anchor_rects: torch.Tensor | None = None,
    pos_iou: float = 0.6,
    neg_iou: float = 0.45,
    dir_offset: float = math.pi / 4,
) -> AnchorTargets:
    """Targets of (L, 7) anchors against B samples' (M_b, 7) GT boxes at once: (B, L, ...) fields.

    ``anchor_rects``: the anchors' (L, 4) :func:`standup_rectangles` when the caller keeps them (fixed anchors).
    Samples are padded to the largest M with columns of IoU 0, which are never a best match (``gt_best > 0``
    is required) nor above a threshold, so each sample's targets are those of :func:`assign_targets` alone.
    """
    n_anchor, b = anchors.shape[0], len(gt_boxes)
    device, dtype = anchors.device, anchors.dtype
    sizes = [int(g.shape[0]) for g in gt_boxes]
    m = max(sizes, default=0)
    labels = torch.full((b, n_anchor), NEGATIVE, dtype=torch.long, device=device)
    box_targets = anchors.new_zeros((b, n_anchor, 7))
    dir_targets = torch.zeros((b, n_anchor), dtype=torch.long, device=device)
    matched = torch.full((b, n_anchor), -1, dtype=torch.long, device=device)
    if m == 0:
        return AnchorTargets(labels, box_targets, dir_targets, matched)
    gt = anchors.new_zeros((b, m, 7))
    real = torch.zeros((b, m), dtype=torch.bool, device=device)
    for i, g in enumerate(gt_boxes):
        gt[i, : sizes[i]] = g.to(device=device, dtype=dtype).reshape(-1, 7)
        real[i, : sizes[i]] = True
    rects = standup_rectangles(anchors) if anchor_rects is None else anchor_rects
    iou = aligned_bev_iou(rects, gt.reshape(b * m, 7)).reshape(n_anchor, b, m).permute(1, 0, 2)  # (B, L, M)
    iou = iou.masked_fill(~real[:, None, :], 0.0)
    best_iou, best_gt = iou.max(dim=2)  # (B, L)
    gt_best = iou.max(dim=1, keepdim=True).values  # (B, 1, M)
    forced = (iou == gt_best) & (gt_best > 0)  # each GT's best anchor(s)
    is_forced = forced.any(dim=2)
    forced_gt = torch.argmax(forced.to(torch.int8), dim=2)
    above = best_iou > pos_iou
    pos = above | is_forced
    match = torch.where(above, best_gt, forced_gt)
    labels[(best_iou >= neg_iou) & ~pos] = IGNORE
    labels[pos] = POSITIVE
    matched[pos] = match[pos]
    sample = torch.arange(b, device=device)[:, None].expand(b, n_anchor)[pos]
    g = gt[sample, match[pos]]
    box_targets[pos] = encode_boxes(g, anchors[None].expand(b, -1, -1)[pos])
    rot = limit_period(g[:, 6] - dir_offset, 0.0, 2 * math.pi)
    dir_targets[pos] = torch.floor(rot / math.pi).long().clamp(0, 1)
    return AnchorTargets(labels, box_targets, dir_targets, matched)
