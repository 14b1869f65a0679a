"""Learning-rate schedules, each a pure function of the training position so a resumed run needs no
scheduler state to continue exactly.

- ``multistep`` (the PointPillars / OpenCOOD default): ``lr * gamma ** (number of milestones <= epoch)``,
  constant within an epoch.
- ``cosine`` (OpenCOOD's ``cosineannealwarm``, used by CoBEVT / Where2comm configs): linear warm-up from
  ``lr * warmup_factor`` over the first ``warmup_epochs``, then cosine decay to ``lr * min_factor`` at the last
  step, updated every step. It reaches a converged model in a fixed budget, which the CPU (lite) scale needs.
"""

from __future__ import annotations

import math
from bisect import bisect_right
from typing import Sequence

import torch


def multistep_lr(base_lr: float, milestones: Sequence[int], gamma: float, epoch: int) -> float:
    return base_lr * gamma ** bisect_right(sorted(milestones), epoch)


def cosine_lr(base_lr: float, *, progress: float, warmup: float, warmup_factor: float = 0.1,
              min_factor: float = 0.01) -> float:
    """Rate at ``progress`` in [0, 1] of the whole run; ``warmup`` is the warm-up share of the run."""
    progress = min(max(progress, 0.0), 1.0)
    if warmup > 0 and progress < warmup:
        return base_lr * (warmup_factor + (1.0 - warmup_factor) * progress / warmup)
    t = (progress - warmup) / max(1.0 - warmup, 1e-12)
    return base_lr * (min_factor + (1.0 - min_factor) * 0.5 * (1.0 + math.cos(math.pi * t)))


def set_lr(optimizer: torch.optim.Optimizer, lr: float) -> None:
    for group in optimizer.param_groups:
        group["lr"] = lr
