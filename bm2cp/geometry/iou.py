"""Bird's-eye-view IoU of boxes: rotated (exact polygon overlap) and axis-aligned (for anchor assignment).

Rotated IoU works on the BEV rectangles of ``(x, y, z, l, w, h, yaw)`` boxes (z and h are ignored, as in the
field's evaluation). It is computed for all pairs at once in numpy float64:

1. Prefilter: pairs whose circumscribed circles (radius ``sqrt(l^2 + w^2) / 2``) or axis-aligned extents do not
   overlap have IoU 0.
2. For the remaining pairs, a's outline is clamped coordinate-wise to b's rectangle in b's frame and the area
   of the clamped loop (Green's theorem, closed form per edge) is the intersection area; see
   :func:`_intersection_area`. Everything is elementwise on (pairs, 4) arrays: no polygon clipping lists, no sort.

Degenerate cases: touching or disjoint boxes give 0 (overlaps below ``1e-14 * size^2`` are rounding noise and
are reported as 0); identical boxes give 1; a zero-size box has zero area and IoU 0 with everything (also with
itself, since the union is empty); empty inputs give (0, M) / (N, 0).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from bm2cp.geometry.boxes import as_boxes, boxes_to_bev_corners, is_tensor

# Candidate pairs per vectorised block: keeps the (pairs, 4) temporaries within a few MB.
_PAIR_CHUNK = 16_384
# Pairs tested per block in the prefilter.
_ROW_CHUNK_ELEMENTS = 4_000_000


def _validated(boxes: Any, name: str) -> np.ndarray:
    b = as_boxes(boxes, name)
    if not np.isfinite(b).all():
        raise ValueError(f"{name} holds NaN or infinite values")
    if (b[:, 3:5] < 0).any():
        raise ValueError(f"{name} has negative sizes (l or w < 0)")
    return b


def _slab_crossings(x0: np.ndarray, dx: np.ndarray, half: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Parameters ``t1 <= t2`` in [0, 1] where the edges ``x0 + t dx`` enter and leave ``|x| <= half``.

    Outside ``[t1, t2]`` an edge is on one side of the slab throughout (edges are straight); an edge with
    ``dx == 0`` gets ``t1 = t2 = 0``, i.e. it is entirely "after" the crossing, with ``x`` constant.
    """
    moving = dx != 0
    ta = np.divide(-half - x0, dx, out=np.zeros_like(x0), where=moving)
    tb = np.divide(half - x0, dx, out=np.zeros_like(x0), where=moving)
    return np.clip(np.minimum(ta, tb), 0.0, 1.0), np.clip(np.maximum(ta, tb), 0.0, 1.0)


def _intersection_area(corners_a: np.ndarray, frame_b: np.ndarray) -> np.ndarray:
    """Overlap area of K pairs: a's BEV corners (K, 4, 2) counter-clockwise, and b as ``frame_b`` (K, 6) =
    ``(x, y, cos yaw, sin yaw, l / 2, w / 2)``.

    In b's frame, b is the rectangle ``R = [-l/2, l/2] x [-w/2, w/2]``. Clamping a's counter-clockwise outline
    coordinate-wise to R (``U = clip(u)``, ``V = clip(v)``) projects each outside part onto R's boundary. The
    clamped loop lies in R, so it winds zero times around points outside R; around a point of R's interior it
    winds as a's outline does (the straight segment from a point to its projection never enters R's interior,
    so the homotopy between the loops avoids that point). Hence ``area(a & b) = loop integral of U dV`` (Green).
    On an edge ``p + t d``, ``V`` is constant (``dV = 0``) outside the v-crossings ``[tv1, tv2]`` and ``U`` is
    ``u(t)`` inside the u-crossings ``[tu1, tu2]`` and ``clip(u)`` of the edge's start / end before / after it;
    the integral is therefore closed-form per edge. Exact: no tolerance, no sort, no special case for touching,
    identical, contained or zero-size boxes; everything is elementwise on (K, 4) arrays.
    """
    dx, dy = corners_a[..., 0] - frame_b[:, 0:1], corners_a[..., 1] - frame_b[:, 1:2]
    c, s = frame_b[:, 2:3], frame_b[:, 3:4]
    u0, v0 = dx * c + dy * s, -dx * s + dy * c
    half_l, half_w = frame_b[:, 4:5], frame_b[:, 5:6]
    u1, v1 = np.roll(u0, -1, axis=1), np.roll(v0, -1, axis=1)
    du, dv = u1 - u0, v1 - v0
    tu1, tu2 = _slab_crossings(u0, du, half_l)
    tv1, tv2 = _slab_crossings(v0, dv, half_w)
    # Integral of U over [tv1, tv2], split by [tu1, tu2]: before (clip of the start), inside (u linear), after.
    m1, m2 = np.maximum(tv1, tu1), np.minimum(tv2, tu2)
    inside = np.maximum(m2 - m1, 0.0) * (u0 + du * (0.5 * (m1 + m2)))
    before = np.maximum(np.minimum(tv2, tu1) - tv1, 0.0) * np.clip(u0, -half_l, half_l)
    after = np.maximum(tv2 - np.maximum(tv1, tu2), 0.0) * np.clip(u1, -half_l, half_l)
    area = (dv * (inside + before + after)).sum(axis=1)
    # Disjoint or touching pairs give sums that are rounding noise (measured below 5e-17 * size^2, with size the
    # extent of a's corners in b's frame); anything below 1e-14 * size^2 is that noise, not an overlap.
    size2 = (np.abs(u0).max(axis=1) + np.abs(v0).max(axis=1)) ** 2
    return np.where(area > 1e-14 * size2, area, 0.0)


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


def standup_rectangles(boxes: Any) -> Any:
    """(N, 4) ``x1, y1, x2, y2`` axis-aligned BEV rectangles enclosing (N, 7) rotated boxes, numpy or torch as
    given; :func:`aligned_bev_iou` of these equals that of the boxes (a caller can compute fixed anchors' once)."""
    xp = np if not is_tensor(boxes) else __import__("torch")
    return xp.stack(_standup(_as_rectangles(boxes, "boxes"), xp), 1)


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
