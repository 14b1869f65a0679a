"""Dense feature communication: every collaborator with data sends its whole BEV map (F-Cooper, V2VNet,
attention fusion ...). A collaborator whose features are invalid (no sensor of the model) sends nothing."""

from __future__ import annotations

import torch

from bm2cp.models.comm.message import pack_collaborators
from bm2cp.models.parts import AgentFeatures, CommOutput, Communication, sample_offsets


class DenseCommunication(Communication):
    """Send all cells; ``mask`` is 1 for the ego and for every valid collaborator."""

    needs_confidence = False

    def forward(
        self,
        features: AgentFeatures,
        *,
        record_len: torch.Tensor,
        to_ego: torch.Tensor,
        confidence: torch.Tensor | None = None,
    ) -> CommOutput:
        a = features.num_agents
        ny, nx = features.grid.shape
        is_ego = torch.zeros(a, dtype=torch.bool, device=features.bev.device)
        offsets = sample_offsets(record_len)
        is_ego[offsets] = True
        sends = (features.valid | is_ego).to(features.bev.dtype)
        mask = sends.view(a, 1, 1, 1).expand(a, 1, ny, nx).contiguous()
        messages = pack_collaborators(bev=features.bev, to_ego=to_ego, record_len=record_len, sends=features.valid)
        return CommOutput(mask=mask, messages=messages)
