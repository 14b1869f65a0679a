"""BM2CP's importance map ``f_cls(F_i)`` (paper Sec. 3.4): a calibrated per-cell object probability.

The paper compares ``f_cls(F_i) in [0, 1]`` with the preference map's thresholds (0 for hybrid cells, 0.5 for
the others): a cell whose importance exceeds 0.5 is "critical". For 0.5 to mean what it says, the importance
must be a probability that the cell is on an object. The detection head's scores are not: they are trained with
a focal loss (which pushes scores down) on anchors that are positive only near box centres, so a
collaborator's cells on a car it sees well rarely pass 0.5, and almost nothing but hybrid cells is sent.

Choice (the paper only says "a classification head"): a small head of its own on each agent's BEV (the
collapsed, fused map ``F_i`` it would send, in its own frame), trained with plain binary cross entropy on the
cells whose centre lies inside a GT box (its BEV footprint). A proper scoring rule on that target makes the
output a calibrated estimate of ``P(cell on an object | features)``, so the paper's 0.5 keeps its meaning.
GT of each agent is the sample's GT moved into that agent's frame (:func:`bm2cp.models.agent_gt.agent_frame_gt`).
"""

from __future__ import annotations

import math
from typing import Sequence

import torch
import torch.nn.functional as F
from torch import nn

from bm2cp.data.sample import Batch
from bm2cp.models.agent_gt import agent_frame_gt
from bm2cp.models.parts import AuxiliaryLoss, BEVGridSpec, ModelOutput

#: Prior object probability of a cell at initialisation (about the share of lite cells inside a GT box).
PRIOR = 0.01


class ImportanceHead(nn.Module):
    """(A, C, ny, nx) BEV -> (A, 1, ny, nx) importance logits (3x3 conv, ReLU, 1x1 conv).

    The 3x3 layer lets a cell's score see its neighbours (a car spans several cells); the last bias starts at
    the prior's logit so that the initial probabilities are the base rate (an empty cell scores it exactly),
    not 0.5.
    """

    def __init__(self, *, channels: int, hidden: int | None = None) -> None:
        super().__init__()
        hidden = hidden or max(8, channels // 2)
        self.net = nn.Sequential(
            nn.Conv2d(channels, hidden, 3, padding=1), nn.ReLU(inplace=True), nn.Conv2d(hidden, 1, 1)
        )
        nn.init.zeros_(self.net[0].bias)  # an empty cell (zero features) then scores exactly the prior
        nn.init.constant_(self.net[2].bias, math.log(PRIOR / (1.0 - PRIOR)))

    def forward(self, bev: torch.Tensor) -> torch.Tensor:
        return self.net(bev)


def box_footprint(boxes: torch.Tensor, grid: BEVGridSpec) -> torch.Tensor:
    """(ny, nx) bool: cells of ``grid`` whose centre lies inside the BEV rectangle of some box.

    Args:
        boxes: (M, 7) ``(x, y, z, l, w, h, yaw)`` in the grid's frame (z and h are ignored).
    """
    centres = grid.cell_centers(boxes.device).reshape(-1, 2)  # (N, 2)
    if boxes.numel() == 0:
        return torch.zeros(grid.shape, dtype=torch.bool, device=boxes.device)
    b = boxes.float()
    d = centres[:, None, :] - b[None, :, :2]  # (N, M, 2)
    c, s = torch.cos(b[:, 6]), torch.sin(b[:, 6])
    along = d[..., 0] * c + d[..., 1] * s  # coordinates in each box's own axes
    across = -d[..., 0] * s + d[..., 1] * c
    inside = (along.abs() <= b[:, 3] / 2) & (across.abs() <= b[:, 4] / 2)
    return inside.any(dim=1).reshape(grid.shape)


def importance_targets(gt: Sequence[torch.Tensor], grid: BEVGridSpec) -> torch.Tensor:
    """(A, 1, ny, nx) float 0 / 1 footprints of each agent's GT (``gt``: A tensors (M_a, 7), own frames)."""
    return torch.stack([box_footprint(g, grid) for g in gt]).unsqueeze(1).float()


class ImportanceLoss(AuxiliaryLoss):
    """``{"importance": weight * BCE}`` of the importance logits of every agent against its GT footprint.

    The mean is over all cells of all agents (a plain, unweighted BCE: any re-weighting of positives would
    shift the probabilities away from calibration). An output without importance logits gives no term.
    """

    def __init__(self, *, weight: float = 1.0, grid: BEVGridSpec) -> None:
        super().__init__()
        if weight < 0:
            raise ValueError(f"importance loss weight {weight} must be >= 0")
        self.weight = float(weight)
        self.grid = grid

    def forward(self, output: ModelOutput, batch: Batch) -> dict[str, torch.Tensor]:
        logits = output.importance
        if logits is None:
            return {}
        target = importance_targets(agent_frame_gt(batch, self.grid), self.grid).to(logits.device)
        return {"importance": self.weight * F.binary_cross_entropy_with_logits(logits, target)}
