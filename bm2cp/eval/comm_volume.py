"""Communication volume in the paper's unit: ``log2(|F|_0)``, the base-2 logarithm of the number of
non-zero (transmitted) feature elements.

Definition used by :class:`~bm2cp.eval.evaluator.DetectionEvaluator`: for each frame, ``num_elements`` is the
total number of elements all collaborators sent to the ego in that frame (the sum of their messages'
``num_elements``); the reported volume is ``log2_volume(mean over frames of num_elements)`` -- the log of the
mean, not the mean of the logs.
"""

from __future__ import annotations

import math


def log2_volume(num_elements: float) -> float:
    """``log2(max(num_elements, 1))``: 0 when nothing (or at most one element) is sent.

    The clamp at 1 keeps the value continuous and non-negative for averages below one element per frame.
    Raises ValueError for negative or non-finite counts.
    """
    n = float(num_elements)
    if not math.isfinite(n) or n < 0:
        raise ValueError(f"num_elements must be a finite count >= 0, got {num_elements!r}")
    return math.log2(max(n, 1.0))
