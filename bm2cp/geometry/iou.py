"""Bird's-eye-view IoU of boxes: rotated (exact polygon overlap) and axis-aligned (for anchor assignment).

Rotated IoU works on the BEV rectangles of ``(x, y, z, l, w, h, yaw)`` boxes (z and h are ignored, as in the
field's evaluation). It is computed for all pairs at once in numpy float64:

1. Prefilter: pairs whose circumscribed circles (radius ``sqrt(l^2 + w^2) / 2``) or axis-aligned extents do not
   overlap have IoU 0.
2. For the remaining pairs, a's outline is clamped in b's frame to b's two slabs (``|u| <= l/2``, then
   ``|v| <= w/2``), inserting the crossing points; the shoelace area of the clamped outline is the intersection
   area (see :func:`_intersection_area`). Everything is elementwise on (pairs, 36) arrays: no sort, no loop.

Degenerate cases: touching or disjoint boxes give 0; identical boxes give 1; a zero-size box has zero area and
IoU 0 with everything (also with itself, since the union is empty); empty inputs give (0, M) / (N, 0).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from bm2cp.geometry.boxes import as_boxes, boxes_to_bev_corners, is_tensor

# Candidate pairs per vectorised block: small enough for the temporaries (~2 kB per pair) to stay in cache.
_PAIR_CHUNK = 4096
# Pairs tested per block in the prefilter.
_ROW_CHUNK_ELEMENTS = 4_000_000


def _validated(boxes: Any, name: str) -> np.ndarray:
    b = as_boxes(boxes, name)
    if not np.isfinite(b).all():
        raise ValueError(f"{name} holds NaN or infinite values")
    if (b[:, 3:5] < 0).any():
        raise ValueError(f"{name} has negative sizes (l or w < 0)")
    return b


def _clamp_path(u: np.ndarray, v: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Clamp the closed paths (K, P) of vertices ``(u, v)`` to the slab ``lo <= u <= hi`` (K, 1).

    Each edge p -> q becomes three vertices: p and the points where it crosses ``u = lo`` and ``u = hi`` (the
    crossing parameters clipped to the edge), all with u clamped. This is the exact image of the path under the
    projection onto the slab, which is linear between those breakpoints. Returns the (K, 3P) path.
    """
    k, p = u.shape
    du = np.roll(u, -1, axis=1) - u
    dv = np.roll(v, -1, axis=1) - v
    moving = du != 0
    ta = np.divide(lo - u, du, out=np.zeros_like(u), where=moving)
    tb = np.divide(hi - u, du, out=np.zeros_like(u), where=moving)
    t1 = np.clip(np.minimum(ta, tb), 0.0, 1.0)
    t2 = np.clip(np.maximum(ta, tb), 0.0, 1.0)
    uu = np.stack([u, u + t1 * du, u + t2 * du], axis=2).reshape(k, 3 * p)
    vv = np.stack([v, v + t1 * dv, v + t2 * dv], axis=2).reshape(k, 3 * p)
    return np.clip(uu, lo, hi), vv


def _intersection_area(corners_a: np.ndarray, frame_b: np.ndarray) -> np.ndarray:
    """Overlap area of K pairs: a's BEV corners (K, 4, 2) counter-clockwise, and b as ``frame_b`` (K, 6) =
    ``(x, y, cos yaw, sin yaw, l / 2, w / 2)``.

    In b's own frame, b is the rectangle ``|u| <= l/2, |v| <= w/2``. Projecting a's boundary (counter-clockwise)
    onto a half-plane maps its outside parts onto the boundary line; the path still winds once around every
    point of ``a`` inside the half-plane and zero times elsewhere, so its shoelace area is the clipped area (detours
    along a line add no area). Doing it for the u slab, then the v slab, gives ``area(a & b)`` exactly, with no
    tolerance, no sorting and no special case for touching, identical or zero-size boxes.
    """
    dx, dy = corners_a[..., 0] - frame_b[:, 0:1], corners_a[..., 1] - frame_b[:, 1:2]
    c, s = frame_b[:, 2:3], frame_b[:, 3:4]
    u, v = dx * c + dy * s, -dx * s + dy * c
    half_l, half_w = frame_b[:, 4:5], frame_b[:, 5:6]
    u, v = _clamp_path(u, v, -half_l, half_l)
    v, u = _clamp_path(v, u, -half_w, half_w)
    area = 0.5 * (u * np.roll(v, -1, axis=1) - np.roll(u, -1, axis=1) * v).sum(axis=1)
    # Disjoint or touching pairs leave a zero-area outline on b's boundary whose shoelace sum is rounding noise
    # of order 1e-16 * size^2; anything below 1e-12 * size^2 is that noise, not an overlap.
    size2 = (np.abs(u).max(axis=1) + np.abs(v).max(axis=1)) ** 2
    return np.where(area > 1e-12 * size2, area, 0.0)


def _candidate_pairs(a: np.ndarray, b: np.ndarray, *, upper_only: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Index pairs (i, j) that may overlap, ``i`` ascending: their circumscribed circles and their axis-aligned
    BEV extents both overlap (each test is necessary, neither implies the other). ``upper_only`` keeps i < j
    (for ``a`` is ``b``).

    A sweep along x finds, for each box of a, the window of b boxes (sorted by x) whose centres are close enough
    in x for the circles to meet; only those pairs are tested, so sparse scenes cost O(N log M + pairs).
    """
    if len(a) == 0 or len(b) == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    ra = 0.5 * np.hypot(a[:, 3], a[:, 4])
    rb = 0.5 * np.hypot(b[:, 3], b[:, 4])
    ea, eb = np.stack(_standup(a, np), axis=1), np.stack(_standup(b, np), axis=1)
    order_b = np.argsort(b[:, 0], kind="stable")
    xb = b[order_b, 0]
    reach = ra + rb.max()
    lo = np.searchsorted(xb, a[:, 0] - reach, side="left")
    hi = np.searchsorted(xb, a[:, 0] + reach, side="right")
    counts = hi - lo
    ends = np.cumsum(counts)
    ia_parts, ib_parts = [], []
    start = 0
    while start < len(a):
        # Rows of a whose windows hold about _ROW_CHUNK_ELEMENTS pairs in total (at least one row).
        base = ends[start - 1] if start else 0
        stop = max(start + 1, int(np.searchsorted(ends, base + _ROW_CHUNK_ELEMENTS, side="right")))
        rows = np.arange(start, stop)
        c = counts[start:stop]
        i = np.repeat(rows, c)
        offsets = np.arange(int(c.sum())) - np.repeat(np.cumsum(c) - c, c)
        j = order_b[np.repeat(lo[start:stop], c) + offsets]
        keep = (a[i, 0] - b[j, 0]) ** 2 + (a[i, 1] - b[j, 1]) ** 2 <= (ra[i] + rb[j]) ** 2
        keep &= (ea[i, 0] <= eb[j, 2]) & (eb[j, 0] <= ea[i, 2]) & (ea[i, 1] <= eb[j, 3]) & (eb[j, 1] <= ea[i, 3])
        if upper_only:
            keep &= i < j
        ia_parts.append(i[keep])
        ib_parts.append(j[keep])
        start = stop
    return np.concatenate(ia_parts).astype(np.int64), np.concatenate(ib_parts).astype(np.int64)


def _pair_iou(a: np.ndarray, b: np.ndarray, ia: np.ndarray, ib: np.ndarray) -> np.ndarray:
    out = np.empty(len(ia))
    area_a, area_b = a[:, 3] * a[:, 4], b[:, 3] * b[:, 4]
    # Per-box quantities once, gathered per pair (trigonometry per pair would dominate the cost).
    corners_a = boxes_to_bev_corners(a)
    frame_b = np.stack([b[:, 0], b[:, 1], np.cos(b[:, 6]), np.sin(b[:, 6]), 0.5 * b[:, 3], 0.5 * b[:, 4]], axis=1)
    for start in range(0, len(ia), _PAIR_CHUNK):
        sa, sb = ia[start:start + _PAIR_CHUNK], ib[start:start + _PAIR_CHUNK]
        inter = _intersection_area(corners_a[sa], frame_b[sb])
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
