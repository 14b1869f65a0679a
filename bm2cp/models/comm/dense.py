"""Dense feature communication: every collaborator with data sends its whole BEV map (F-Cooper, V2VNet,
attention fusion ...). A collaborator whose features are invalid (no sensor of the model) sends nothing."""

from __future__ import annotations

import torch

from bm2cp.models.comm.send import send_cells
from bm2cp.models.parts import AgentFeatures, CommOutput, Communication


class DenseCommunication(Communication):
    """Send all cells; ``mask`` is 1 for the ego and for every valid collaborator."""

    needs_confidence = False
    reads_maps = False

    def forward(
        self,
        features: AgentFeatures,
        *,
        record_len: torch.Tensor,
        to_ego: torch.Tensor,
        confidence: torch.Tensor | None = None,
    ) -> CommOutput:
        return send_cells(features, record_len=record_len, to_ego=to_ego, selection=None)
