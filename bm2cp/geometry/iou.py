"""Bird's-eye-view IoU of boxes: rotated (exact polygon overlap) and axis-aligned (for anchor assignment).

Rotated IoU works on the BEV rectangles of ``(x, y, z, l, w, h, yaw)`` boxes (z and h are ignored, as in the
field's evaluation). It is computed for all pairs at once in numpy float64:

1. Prefilter: pairs whose circumscribed circles (radius ``sqrt(l^2 + w^2) / 2``) do not overlap have IoU 0.
2. For the remaining pairs, the intersection polygon's vertices are the corners of each box lying inside the
   other plus the crossings of their 4 x 4 edges (at most 8 distinct points, 24 candidates with duplicates).
   The intersection is convex, so sorting the valid candidates by angle about their mean gives its boundary;
   its area comes from the shoelace formula (duplicates and padding add zero-length edges only).

Degenerate cases: touching or disjoint boxes give 0; identical boxes give 1; a zero-size box has zero area and
IoU 0 with everything (also with itself, since the union is empty); empty inputs give (0, M) / (N, 0).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from bm2cp.geometry.boxes import as_boxes, boxes_to_bev_corners, is_tensor

# Candidate pairs handled per vectorised block: bounds the temporaries (~1 kB per pair) to tens of MB.
_PAIR_CHUNK = 32_768
# Rows of the centre-distance matrix per block in the prefilter.
_ROW_CHUNK_ELEMENTS = 4_000_000


def _validated(boxes: Any, name: str) -> np.ndarray:
    b = as_boxes(boxes, name)
    if not np.isfinite(b).all():
        raise ValueError(f"{name} holds NaN or infinite values")
    if (b[:, 3:5] < 0).any():
        raise ValueError(f"{name} has negative sizes (l or w < 0)")
    return b


def _cross(ax: np.ndarray, ay: np.ndarray, bx: np.ndarray, by: np.ndarray) -> np.ndarray:
    return ax * by - ay * bx


def _inside(px: np.ndarray, py: np.ndarray, boxes: np.ndarray, eps: np.ndarray) -> np.ndarray:
    """(K, V) points against K boxes (K, 7): inside or on the boundary, within ``eps`` (K, 1)."""
    dx, dy = px - boxes[:, 0:1], py - boxes[:, 1:2]
    c, s = np.cos(boxes[:, 6:7]), np.sin(boxes[:, 6:7])
    lx, ly = dx * c + dy * s, -dx * s + dy * c
    return (np.abs(lx) <= 0.5 * boxes[:, 3:4] + eps) & (np.abs(ly) <= 0.5 * boxes[:, 4:5] + eps)


def _intersection_area(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Overlap area of K box pairs ``a[k]``, ``b[k]`` (both (K, 7)) in the BEV plane."""
    ca, cb = boxes_to_bev_corners(a), boxes_to_bev_corners(b)  # (K, 4, 2)
    scale = np.maximum(np.abs(ca).max(axis=(1, 2)), np.abs(cb).max(axis=(1, 2))) + 1.0
    eps = (1e-10 * scale)[:, None]
    ax, ay, bx, by = ca[..., 0], ca[..., 1], cb[..., 0], cb[..., 1]
    in_a = _inside(ax, ay, b, eps)  # corners of a inside b
    in_b = _inside(bx, by, a, eps)

    # Edge i of a: a_i + t r_i; edge j of b: b_j + u s_j; all 16 combinations as (K, 4, 4).
    rx, ry = np.roll(ax, -1, axis=1) - ax, np.roll(ay, -1, axis=1) - ay
    sx, sy = np.roll(bx, -1, axis=1) - bx, np.roll(by, -1, axis=1) - by
    rx, ry, a0x, a0y = rx[:, :, None], ry[:, :, None], ax[:, :, None], ay[:, :, None]
    sx, sy, b0x, b0y = sx[:, None, :], sy[:, None, :], bx[:, None, :], by[:, None, :]
    denom = _cross(rx, ry, sx, sy)
    qx, qy = b0x - a0x, b0y - a0y
    parallel = np.abs(denom) <= 1e-12 * scale[:, None, None] ** 2
    safe = np.where(parallel, 1.0, denom)
    t = _cross(qx, qy, sx, sy) / safe
    u = _cross(qx, qy, rx, ry) / safe
    tol = 1e-10
    hit = ~parallel & (t >= -tol) & (t <= 1 + tol) & (u >= -tol) & (u <= 1 + tol)
    ix, iy = a0x + t * rx, a0y + t * ry

    k = len(a)
    px = np.concatenate([ax, bx, ix.reshape(k, 16)], axis=1)  # (K, 24)
    py = np.concatenate([ay, by, iy.reshape(k, 16)], axis=1)
    valid = np.concatenate([in_a, in_b, hit.reshape(k, 16)], axis=1)
    count = valid.sum(axis=1)
    cx = np.where(valid, px, 0.0).sum(axis=1) / np.maximum(count, 1)
    cy = np.where(valid, py, 0.0).sum(axis=1) / np.maximum(count, 1)
    angle = np.where(valid, np.arctan2(py - cy[:, None], px - cx[:, None]), np.inf)
    order = np.argsort(angle, axis=1, kind="stable")
    px, py = np.take_along_axis(px, order, axis=1), np.take_along_axis(py, order, axis=1)
    valid = np.take_along_axis(valid, order, axis=1)
    # Invalid candidates (sorted last) collapse onto the first vertex: their edges have zero length.
    px = np.where(valid, px, px[:, :1])
    py = np.where(valid, py, py[:, :1])
    area = 0.5 * np.abs((px * np.roll(py, -1, axis=1) - np.roll(px, -1, axis=1) * py).sum(axis=1))
    return np.where(count >= 3, area, 0.0)


def _candidate_pairs(a: np.ndarray, b: np.ndarray, *, upper_only: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Index pairs (i, j) whose circumscribed circles overlap; ``upper_only`` keeps i < j (a is b)."""
    ra = 0.5 * np.hypot(a[:, 3], a[:, 4])
    rb = 0.5 * np.hypot(b[:, 3], b[:, 4])
    rows = max(1, _ROW_CHUNK_ELEMENTS // max(len(b), 1))
    ia_parts, ib_parts = [], []
    for start in range(0, len(a), rows):
        sl = slice(start, start + rows)
        d2 = (a[sl, None, 0] - b[None, :, 0]) ** 2 + (a[sl, None, 1] - b[None, :, 1]) ** 2
        close = d2 <= (ra[sl, None] + rb[None, :]) ** 2
        if upper_only:
            close &= np.arange(start, start + close.shape[0])[:, None] < np.arange(len(b))[None, :]
        i, j = np.nonzero(close)
        ia_parts.append(i + start)
        ib_parts.append(j)
    if not ia_parts:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    return np.concatenate(ia_parts).astype(np.int64), np.concatenate(ib_parts).astype(np.int64)


def _pair_iou(a: np.ndarray, b: np.ndarray, ia: np.ndarray, ib: np.ndarray) -> np.ndarray:
    out = np.empty(len(ia))
    area_a, area_b = a[:, 3] * a[:, 4], b[:, 3] * b[:, 4]
    for start in range(0, len(ia), _PAIR_CHUNK):
        sa, sb = ia[start:start + _PAIR_CHUNK], ib[start:start + _PAIR_CHUNK]
        inter = _intersection_area(a[sa], b[sb])
        # Clip against rounding: the overlap can never exceed the smaller box.
        inter = np.minimum(inter, np.minimum(area_a[sa], area_b[sb]))
        union = area_a[sa] + area_b[sb] - inter
        out[start:start + _PAIR_CHUNK] = np.where(union > 0, inter / np.where(union > 0, union, 1.0), 0.0)
    return out


def bev_iou_sparse(a: Any, b: Any, *, upper_only: bool = False) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Rotated BEV IoU of the pairs that may overlap: ``(ia, ib, iou)``, each (K,), all other pairs have IoU 0.

    ``upper_only=True`` (with ``b`` the same boxes as ``a``) returns only pairs with ``ia < ib``.
    """
    a, b = _validated(a, "a"), _validated(b, "b")
    ia, ib = _candidate_pairs(a, b, upper_only=upper_only)
    return ia, ib, _pair_iou(a, b, ia, ib)


def bev_iou(a: Any, b: Any) -> np.ndarray:
    """Rotated BEV IoU matrix (N, M) float64 of boxes a (N, 7) and b (M, 7) (numpy or torch; numpy out)."""
    a, b = _validated(a, "a"), _validated(b, "b")
    out = np.zeros((len(a), len(b)))
    ia, ib = _candidate_pairs(a, b)
    out[ia, ib] = _pair_iou(a, b, ia, ib)
    return out


def _standup(boxes: Any, xp: Any) -> tuple[Any, Any, Any, Any]:
    """Axis-aligned BEV extent (x1, y1, x2, y2) of (N, 7) rotated boxes or (N, 4) ``x1, y1, x2, y2`` boxes."""
    if boxes.shape[-1] == 4:
        return boxes[:, 0], boxes[:, 1], boxes[:, 2], boxes[:, 3]
    c, s = xp.abs(xp.cos(boxes[:, 6])), xp.abs(xp.sin(boxes[:, 6]))
    hx = 0.5 * (boxes[:, 3] * c + boxes[:, 4] * s)
    hy = 0.5 * (boxes[:, 3] * s + boxes[:, 4] * c)
    return boxes[:, 0] - hx, boxes[:, 1] - hy, boxes[:, 0] + hx, boxes[:, 1] + hy


def _as_rectangles(boxes: Any, name: str) -> Any:
    if boxes.ndim == 2 and boxes.shape[1] in (4, 7):
        return boxes
    if boxes.ndim == 1 and boxes.shape[0] in (4, 7):
        return boxes.reshape(1, -1)
    if boxes.numel() == 0 if hasattr(boxes, "numel") else boxes.size == 0:
        return boxes.reshape(0, 7)
    raise ValueError(f"{name} must have shape (N, 7) boxes or (N, 4) x1, y1, x2, y2, got {tuple(boxes.shape)}")


def aligned_bev_iou(a: Any, b: Any) -> Any:
    """Axis-aligned BEV IoU (N, M) for anchor assignment; numpy in -> numpy float64 out, torch in -> torch out.

    Boxes are (N, 7) rotated boxes, replaced by the axis-aligned rectangle enclosing their rotated BEV corners
    (the field's "standup" boxes, exact for yaw 0 and 90 degrees), or (N, 4) ``x1, y1, x2, y2`` rectangles.
    Torch keeps the inputs' device and dtype (both inputs must share them); zero-area unions give 0.
    """
    if is_tensor(a) or is_tensor(b):
        import torch

        xp = torch
        a = a if is_tensor(a) else torch.as_tensor(a, device=b.device, dtype=b.dtype)
        b = b if is_tensor(b) else torch.as_tensor(b, device=a.device, dtype=a.dtype)
    else:
        xp = np
        a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    a, b = _as_rectangles(a, "a"), _as_rectangles(b, "b")
    ax1, ay1, ax2, ay2 = _standup(a, xp)
    bx1, by1, bx2, by2 = _standup(b, xp)
    iw = (xp.minimum(ax2[:, None], bx2[None, :]) - xp.maximum(ax1[:, None], bx1[None, :])).clip(min=0)
    ih = (xp.minimum(ay2[:, None], by2[None, :]) - xp.maximum(ay1[:, None], by1[None, :])).clip(min=0)
    inter = iw * ih
    area_a = ((ax2 - ax1) * (ay2 - ay1))[:, None]
    area_b = ((bx2 - bx1) * (by2 - by1))[None, :]
    union = area_a + area_b - inter
    positive = union > 0
    return xp.where(positive, inter / xp.where(positive, union, xp.ones_like(union)), xp.zeros_like(union))
