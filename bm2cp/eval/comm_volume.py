"""Communication volume on a log scale: ``log2`` of a count of what collaborators send to the ego per frame.

Counts (:class:`~bm2cp.models.comm.message.Message`, summed per frame by the engine / evaluator):
- the paper's Comm (Sec. 4.1): ``log2(|F|_0)``, the L0 norm, i.e. the *non-zero* transmitted feature values
  (``num_nonzero``; result key ``communication.log2_l0``);
- every transmitted feature value, zero or not (``num_value_elements``; ``log2_value_elements``);
- every transmitted number, values and sparse indices (``num_elements``; ``log2_volume``), and bytes.
Post-ReLU BEV messages hold many exact zeros, so the L0 measure is the smallest of the three.

Definition used by :class:`~bm2cp.eval.evaluator.DetectionEvaluator`: for each frame, a count is the total
over all messages collaborators sent to the ego in that frame; the reported volume is ``log2_volume(mean over
frames of the count)`` -- the log of the mean, not the mean of the logs.
"""

from __future__ import annotations

import math


def log2_volume(num_elements: float) -> float:
    """``log2(max(num_elements, 1))`` of any of the counts above: 0 when nothing (or at most one element) is sent.

    The clamp at 1 keeps the value continuous and non-negative for averages below one element per frame.
    Raises ValueError for negative or non-finite counts.
    """
    n = float(num_elements)
    if not math.isfinite(n) or n < 0:
        raise ValueError(f"num_elements must be a finite count >= 0, got {num_elements!r}")
    return math.log2(max(n, 1.0))
