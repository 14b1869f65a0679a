"""Several auxiliary losses as one :class:`AuxiliaryLoss` (e.g. BM2CP's depth and importance losses)."""

from __future__ import annotations

from typing import Sequence

import torch
from torch import nn

from bm2cp.data.sample import Batch
from bm2cp.models.parts import AuxiliaryLoss, ModelOutput


class AuxiliaryLosses(AuxiliaryLoss):
    """The union of the terms of ``losses``; two losses giving a term of the same name is an error."""

    def __init__(self, losses: Sequence[AuxiliaryLoss]) -> None:
        super().__init__()
        self.losses = nn.ModuleList(losses)

    def forward(self, output: ModelOutput, batch: Batch) -> dict[str, torch.Tensor]:
        terms: dict[str, torch.Tensor] = {}
        for loss in self.losses:
            for name, value in loss(output, batch).items():
                if name in terms:
                    raise ValueError(f"two auxiliary losses give a term named {name!r}")
                terms[name] = value
        return terms


def combine(losses: Sequence[AuxiliaryLoss]) -> AuxiliaryLoss | None:
    """None for no loss, the loss itself for one, :class:`AuxiliaryLosses` for several."""
    if not losses:
        return None
    return losses[0] if len(losses) == 1 else AuxiliaryLosses(losses)
