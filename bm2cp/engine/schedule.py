"""Learning-rate schedule: multi-step decay by epoch (the field's PointPillars / OpenCOOD schedule).

The rate is a pure function of the epoch, ``lr * gamma ** (number of milestones <= epoch)``, so a resumed
run needs no scheduler state to continue exactly.
"""

from __future__ import annotations

from bisect import bisect_right
from typing import Sequence

import torch


def multistep_lr(base_lr: float, milestones: Sequence[int], gamma: float, epoch: int) -> float:
    return base_lr * gamma ** bisect_right(sorted(milestones), epoch)


def set_lr(optimizer: torch.optim.Optimizer, lr: float) -> None:
    for group in optimizer.param_groups:
        group["lr"] = lr
