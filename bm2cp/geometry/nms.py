"""Rotated non-maximum suppression in bird's-eye view, on top of :func:`bm2cp.geometry.iou.bev_iou_sparse`."""

from __future__ import annotations

from typing import Any

import numpy as np

from bm2cp.geometry.boxes import as_numpy, is_tensor
from bm2cp.geometry.iou import bev_iou_sparse


def rotated_nms(boxes: Any, scores: Any, iou_threshold: float, max_out: int | None = None) -> Any:
    """Greedy rotated BEV NMS: visit boxes by descending score, keep one unless it overlaps a kept box.

    Args:
        boxes: (N, 7) ``(x, y, z, l, w, h, yaw)``, numpy or torch on any device.
        scores: (N,) scores, same kind as ``boxes``.
        iou_threshold: a box is suppressed when its BEV IoU with a kept box is strictly greater than this
            (the field's ``>`` convention; ``iou_threshold=0`` still keeps touching boxes).
        max_out: keep at most this many boxes (None = no limit).

    Returns:
        keep (K,) int64 indices into ``boxes``, sorted by descending score (ties: lower index first); numpy for
        numpy input, a ``torch.long`` tensor on the input's device for torch input.
    """
    device = boxes.device if is_tensor(boxes) else None
    b = as_numpy(boxes)
    s = as_numpy(scores).reshape(-1)
    n = len(s)
    if b.size == 0 and n == 0:
        keep = np.zeros(0, dtype=np.int64)
    else:
        if b.ndim != 2 or b.shape != (n, 7):
            raise ValueError(f"boxes must be (N, 7) with N = len(scores) = {n}, got {b.shape}")
        if max_out is not None and max_out < 0:
            raise ValueError(f"max_out must be >= 0, got {max_out}")
        order = np.argsort(-s, kind="stable")
        ia, ib, iou = bev_iou_sparse(b[order], b[order], upper_only=True)
        # Adjacency in score order: for each position, the later (lower-score) positions it would suppress.
        over = iou > iou_threshold
        ia, ib = ia[over], ib[over]
        starts = np.searchsorted(ia, np.arange(n + 1))  # ia is sorted (row-major nonzero)
        suppressed = np.zeros(n, dtype=bool)
        kept: list[int] = []
        limit = n if max_out is None else max_out
        # One iteration per box (not per pair); each kept box suppresses its neighbours in one vector step.
        for pos in range(n):
            if len(kept) >= limit:
                break
            if suppressed[pos]:
                continue
            kept.append(pos)
            suppressed[ib[starts[pos]:starts[pos + 1]]] = True
        keep = order[np.asarray(kept, dtype=np.int64)]
    if device is not None:
        import torch

        return torch.as_tensor(keep, dtype=torch.long, device=device)
    return keep.astype(np.int64)
