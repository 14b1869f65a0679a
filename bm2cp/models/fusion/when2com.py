"""When2com's fusion (Liu et al., CVPR 2020, Sec. 3): the ego's map is the attention-weighted sum of the
agents' maps, F~_0 = sum_j a_j F^_j, one scalar weight per agent (not per cell), the ego's own included.

The weights a_j are chosen by :class:`~bm2cp.models.comm.when2com.When2comCommunication` during its handshake
(soft in training, pruned at test) and arrive as ``AgentContext.agent_weights``; the maps F^_j are the
received ones, warped into the ego frame (zeros outside a collaborator's view and for collaborators that sent
nothing, whose weight is 0). The fusion has no parameters of its own.

Consequence on BEV maps (kept, as the original and OpenCOOD/HEAL do it): where only the ego sees, the fused
cell is ``a_0 F_0``, the ego's own feature scaled by its weight, and ``a_0`` falls with the number of agents
(``experiments/when2com_probe.py`` prints it for a trained run). The original's agents all observe the same
scene, so its maps are never empty there.
"""

from __future__ import annotations

import torch

from bm2cp.models.fusion.collab import pad_agents
from bm2cp.models.parts import AgentContext, CollabFusion


class When2comFusion(CollabFusion):
    """``forward(features (A_tot, C, H, W) in each ego frame, mask, record_len (B,), *, context)`` ->
    (B, C, H, W) = per sample sum over its agents of ``context.agent_weights[a] * features[a]``."""

    needs_context = True

    def __init__(self, *, channels: int) -> None:
        super().__init__()
        self.out_channels = channels

    def forward(self, features: torch.Tensor, mask: torch.Tensor, record_len: torch.Tensor, *,
                context: AgentContext) -> torch.Tensor:
        if context.agent_weights is None:
            raise ValueError("When2com fusion needs the communication's per-agent weights")
        w = context.agent_weights.to(features.dtype).view(-1, 1)
        x, _ = pad_agents(features, mask, record_len)
        weights, _ = pad_agents(w, w, record_len)  # (B, A_max, 1), padding slots 0
        return (x * weights[:, :, :, None, None]).sum(dim=1)
