"""3-D boxes: corners, BEV corners, fitting boxes to corners, frame transforms, point membership, range masks.

A box is ``(x, y, z, l, w, h, yaw)``: centre, full sizes (l along the heading, w across it, h up), yaw
counter-clockwise about z from the x axis, in whatever right-handed frame the caller's boxes live in.

Corner order of :func:`boxes_to_corners`, box frame (+x forward along the heading, +y left, +z up), seen from
above with the heading pointing up the page::

                 front (+x)
               0 ---------- 3          0  (+l/2, +w/2)  front-left       bottom corners 0-3 at z - h/2,
               |            |          1  (-l/2, +w/2)  rear-left        top corners 4-7 at z + h/2 with
      left (+y)|     ^      |right     2  (-l/2, -w/2)  rear-right       corner i + 4 straight above corner i
               |     |      |          3  (+l/2, -w/2)  front-right
               1 ---------- 2
                  rear

So corners 0-3 are the bottom face counter-clockwise seen from above starting front-left, 4-7 the top face in
the same order (corner ``i + 4`` is straight above corner ``i``), and ``corners[0] - corners[1]`` points along
the heading. Every function computes in numpy float64; torch tensors are accepted and converted (results are
numpy) except :func:`limit_period`, which keeps the input's type.
"""

from __future__ import annotations

import sys
from typing import Any

import numpy as np

# Sign pattern of the bottom corners in the box frame (x = along l, y = along w); see the module docstring.
_CORNER_SIGNS = np.array([[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]])
# Points per chunk in points_in_boxes: bounds the (chunk, N) temporaries to a few tens of MB.
_POINTS_CHUNK_ELEMENTS = 4_000_000


def is_tensor(x: Any) -> bool:
    """True for a torch tensor. Checks ``sys.modules`` so that numpy-only callers never import torch."""
    torch = sys.modules.get("torch")
    return torch is not None and isinstance(x, torch.Tensor)


def as_numpy(x: Any, *, dtype: Any = np.float64) -> np.ndarray:
    """numpy array of ``dtype`` from a numpy array, a list or a torch tensor on any device."""
    if is_tensor(x):
        x = x.detach().cpu().numpy()
    return np.asarray(x, dtype=dtype)


def as_boxes(boxes: Any, name: str = "boxes") -> np.ndarray:
    """(N, 7) float64 view of ``boxes``; a single box (7,) becomes (1, 7); (0,) and (0, k) become (0, 7)."""
    arr = as_numpy(boxes)
    if arr.size == 0:
        return np.zeros((0, 7))
    if arr.ndim == 1:
        arr = arr[None, :]
    if arr.ndim != 2 or arr.shape[1] != 7:
        raise ValueError(f"{name} must have shape (N, 7) (x, y, z, l, w, h, yaw), got {arr.shape}")
    return arr


def limit_period(val: Any, offset: float = 0.5, period: float = 2.0 * np.pi) -> Any:
    """Wrap angles into ``[-offset * period, (1 - offset) * period)``; default ``[-pi, pi)``.

    Works on floats, numpy arrays and torch tensors (same type out).
    """
    if is_tensor(val):
        return val - (val / period + offset).floor() * period
    return val - np.floor(np.asarray(val) / period + offset) * period


def boxes_to_bev_corners(boxes: Any) -> np.ndarray:
    """(N, 7) boxes -> (N, 4, 2) float64 BEV corners (x, y), counter-clockwise from front-left (corners 0-3)."""
    b = as_boxes(boxes)
    c, s = np.cos(b[:, 6]), np.sin(b[:, 6])
    local = _CORNER_SIGNS[None, :, :] * (0.5 * b[:, None, 3:5])  # (N, 4, 2)
    x = local[..., 0] * c[:, None] - local[..., 1] * s[:, None] + b[:, None, 0]
    y = local[..., 0] * s[:, None] + local[..., 1] * c[:, None] + b[:, None, 1]
    return np.stack([x, y], axis=-1)


def boxes_to_corners(boxes: Any) -> np.ndarray:
    """(N, 7) boxes -> (N, 8, 3) float64 corners in the order of the module docstring (0-3 bottom, 4-7 top)."""
    b = as_boxes(boxes)
    bev = boxes_to_bev_corners(b)
    z_low = (b[:, 2] - 0.5 * b[:, 5])[:, None, None] * np.ones((1, 4, 1))
    z_high = z_low + b[:, None, None, 5]
    bottom = np.concatenate([bev, z_low], axis=-1)
    top = np.concatenate([bev, z_high], axis=-1)
    return np.concatenate([bottom, top], axis=1)


def _min_area_rectangles(xy: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Minimum-area enclosing rectangle of each (N, P, 2) point set, trying every point pair's direction.

    Returns centre (N, 2), extent along the direction (N,), extent across it (N,), direction angle (N,).
    The sides of the minimum-area rectangle contain a hull edge, and every hull edge joins two of the points.
    """
    n, p, _ = xy.shape
    i, j = np.triu_indices(p, k=1)
    d = xy[:, j, :] - xy[:, i, :]  # (N, Q, 2)
    length = np.linalg.norm(d, axis=-1)
    scale = np.maximum(np.abs(xy).max(axis=(1, 2)), 1.0)
    valid = length > 1e-9 * scale[:, None]
    angle = np.arctan2(d[..., 1], d[..., 0])
    u = np.stack([np.cos(angle), np.sin(angle)], axis=-1)  # (N, Q, 2)
    v = np.stack([-u[..., 1], u[..., 0]], axis=-1)
    pu = np.einsum("nqc,npc->nqp", u, xy)
    pv = np.einsum("nqc,npc->nqp", v, xy)
    ext_u = pu.max(-1) - pu.min(-1)
    ext_v = pv.max(-1) - pv.min(-1)
    area = np.where(valid, ext_u * ext_v, np.inf)
    # All points coincide (zero-size box): any direction will do; pick the first pair.
    best = np.argmin(area, axis=1)
    rows = np.arange(n)
    cu = 0.5 * (pu.max(-1) + pu.min(-1))[rows, best]
    cv = 0.5 * (pv.max(-1) + pv.min(-1))[rows, best]
    ub, vb = u[rows, best], v[rows, best]
    centre = cu[:, None] * ub + cv[:, None] * vb
    return centre, ext_u[rows, best], ext_v[rows, best], angle[rows, best]


def corners_to_boxes(corners: Any, *, order_tolerance: float = 1e-3) -> np.ndarray:
    """Fit (N, 7) boxes to (N, 8, 3) corners given in any order (e.g. DAIR-V2X ``world_8_points``).

    - Height: the mean z of the 4 highest corners minus that of the 4 lowest; z centre: the mean of all 8.
    - x, y, l, w, yaw: the minimum-area rectangle enclosing the 8 corners seen from above.
    - Heading: corners carry no front/back, so by default ``l >= w`` and yaw is the direction of the longer side
      wrapped to ``[-pi/2, pi/2)`` (the usual vehicle convention). When the corners are in this module's order
      (:func:`boxes_to_corners`, matched within ``order_tolerance`` metres), the exact ``(l, w, yaw)`` with yaw
      in ``[-pi, pi)`` are recovered instead, so ``corners_to_boxes(boxes_to_corners(b))`` round-trips.
    """
    c = as_numpy(corners)
    if c.size == 0:
        return np.zeros((0, 7))
    if c.ndim != 3 or c.shape[1:] != (8, 3):
        raise ValueError(f"corners must have shape (N, 8, 3), got {c.shape}")
    z_sorted = np.sort(c[..., 2], axis=1)
    h = z_sorted[:, 4:].mean(axis=1) - z_sorted[:, :4].mean(axis=1)
    z = c[..., 2].mean(axis=1)
    centre, ext_u, ext_v, angle = _min_area_rectangles(c[..., :2])
    swap = ext_v > ext_u
    l = np.where(swap, ext_v, ext_u)
    w = np.where(swap, ext_u, ext_v)
    yaw = limit_period(np.where(swap, angle + 0.5 * np.pi, angle), offset=0.5, period=np.pi)
    boxes = np.stack([centre[:, 0], centre[:, 1], z, l, w, h, yaw], axis=1)

    # Ordered input: of the four boxes describing the same solid, pick the one reproducing the corner order.
    candidates = []
    for dyaw, swap_lw in ((0.0, False), (np.pi, False), (0.5 * np.pi, True), (-0.5 * np.pi, True)):
        cand = boxes.copy()
        cand[:, 6] = limit_period(boxes[:, 6] + dyaw)
        if swap_lw:
            cand[:, 3], cand[:, 4] = boxes[:, 4], boxes[:, 3]
        candidates.append(cand)
    stacked = np.stack(candidates, axis=1)  # (N, 4, 7)
    err = np.linalg.norm(boxes_to_corners(stacked.reshape(-1, 7)).reshape(-1, 4, 8, 3) - c[:, None], axis=-1)
    err = err.max(axis=-1)  # (N, 4)
    best = np.argmin(err, axis=1)
    ordered = err[np.arange(len(c)), best] <= order_tolerance
    boxes[ordered] = stacked[np.arange(len(c)), best][ordered]
    return boxes


def transform_boxes(boxes: Any, transform: Any) -> np.ndarray:
    """Express (N, 7) boxes given in frame a in frame b, with ``transform`` = T_a_to_b (4, 4).

    The centre is transformed as a point; the new yaw is the heading of the rotated heading vector
    ``R @ (cos yaw, sin yaw, 0)`` projected to the ground plane. Boxes stay upright (about z), so roll and pitch of
    ``transform`` only move the centre and tilt the heading before projection. ``transform`` may also hold a
    reflection (a flip augmentation: the heading vector flips with it) and a uniform scale ``s``
    (``|det R| = s^3``; sizes are multiplied by ``s``); rigid transforms leave sizes unchanged.
    """
    b = as_boxes(boxes).copy()
    t = as_numpy(transform)
    if t.shape != (4, 4):
        raise ValueError(f"transform must be 4x4, got {t.shape}")
    if len(b) == 0:
        return b
    b[:, :3] = b[:, :3] @ t[:3, :3].T + t[:3, 3]
    scale = abs(np.linalg.det(t[:3, :3])) ** (1.0 / 3.0)
    if not np.isclose(scale, 1.0, rtol=0.0, atol=1e-9):
        b[:, 3:6] *= scale
    heading = np.stack([np.cos(b[:, 6]), np.sin(b[:, 6]), np.zeros(len(b))], axis=1) @ t[:3, :3].T
    b[:, 6] = np.arctan2(heading[:, 1], heading[:, 0])
    return b


def points_in_boxes(points: Any, boxes: Any) -> np.ndarray:
    """(P, >=3) points x (N, 7) boxes -> (P, N) bool, True where a point lies inside or on a box (inclusive)."""
    pts = as_numpy(points)
    b = as_boxes(boxes)
    if pts.ndim != 2 or (pts.shape[1] < 3 and pts.shape[0] > 0):
        raise ValueError(f"points must have shape (P, >=3), got {pts.shape}")
    out = np.zeros((len(pts), len(b)), dtype=bool)
    if len(pts) == 0 or len(b) == 0:
        return out
    c, s = np.cos(b[:, 6]), np.sin(b[:, 6])
    half = 0.5 * b[:, 3:6]
    chunk = max(1, _POINTS_CHUNK_ELEMENTS // len(b))
    for start in range(0, len(pts), chunk):
        p = pts[start:start + chunk, :3]
        dx = p[:, 0:1] - b[None, :, 0]
        dy = p[:, 1:2] - b[None, :, 1]
        dz = p[:, 2:3] - b[None, :, 2]
        # Rotate the offset by -yaw into the box frame.
        lx = dx * c + dy * s
        ly = -dx * s + dy * c
        out[start:start + chunk] = (np.abs(lx) <= half[:, 0]) & (np.abs(ly) <= half[:, 1]) & (np.abs(dz) <= half[:, 2])
    return out


def boxes_in_range(boxes: Any, pc_range: Any, mode: str = "all_corners", *, check_z: bool = True) -> np.ndarray:
    """(N,) bool mask of boxes inside ``pc_range = (x_min, y_min, z_min, x_max, y_max, z_max)`` (inclusive).

    ``mode="all_corners"``: all 8 corners inside (the field's GT filter; with ``check_z=False`` only x, y are
    checked, the field's filter of predictions after NMS). ``mode="center"``: the centre inside.
    """
    b = as_boxes(boxes)
    r = as_numpy(pc_range).reshape(-1)
    if r.shape != (6,):
        raise ValueError(f"pc_range must have 6 numbers (x_min, y_min, z_min, x_max, y_max, z_max), got {r.shape}")
    dims = 3 if check_z else 2
    lo, hi = r[:dims], r[3:3 + dims]
    if mode == "all_corners":
        pts = boxes_to_corners(b)[..., :dims]
        return ((pts >= lo) & (pts <= hi)).all(axis=(1, 2))
    if mode == "center":
        return ((b[:, :dims] >= lo) & (b[:, :dims] <= hi)).all(axis=1)
    raise ValueError(f"mode must be 'all_corners' or 'center', got {mode!r}")
