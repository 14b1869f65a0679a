"""Simple collaborative fusions: F-Cooper's max and a concat fusion, plus the agent padding they share and
the wrapping of a fused ego map for a backbone that runs after the fusion (:func:`fused_features`).

All take ``features`` (A_tot, C, ny, nx) already in each sample's ego frame (ego first per sample), ``mask``
(A_tot, 1, ny, nx) = 1 where a map holds received data, and ``record_len`` (B,); they return (B, C, ny, nx).
The ego's mask is all ones (it needs no link to itself).
"""

from __future__ import annotations

import torch
from torch import nn

from bm2cp.models.parts import AgentFeatures, BEVGridSpec, CollabFusion


def pad_agents(
    features: torch.Tensor, mask: torch.Tensor, record_len: torch.Tensor
) -> tuple[torch.Tensor, torch.Tensor]:
    """(A_tot, C, H, W) + (A_tot, 1, H, W) -> (B, A_max, C, H, W) + (B, A_max, 1, H, W), padding masked out."""
    counts = record_len.to(features.device).long()
    b, a_max = int(counts.numel()), int(counts.max())
    sample = torch.repeat_interleave(torch.arange(b, device=features.device), counts)
    starts = torch.cumsum(counts, 0) - counts
    slot = torch.arange(features.shape[0], device=features.device) - starts[sample]
    out = features.new_zeros((b, a_max) + tuple(features.shape[1:]))
    out = out.index_put((sample, slot), features)
    m = mask.new_zeros((b, a_max) + tuple(mask.shape[1:]))
    m = m.index_put((sample, slot), mask)
    return out, m


def fused_features(fused: torch.Tensor, grid: BEVGridSpec) -> AgentFeatures:
    """(B, C, ny, nx) fused ego maps -> :class:`AgentFeatures` of B valid egos (ego frames) on ``grid``.

    ``occupancy`` is 1 where the fused map holds a non-zero feature: on pillar features (post-ReLU, zero at an
    empty pillar) that is where the ego or a collaborator saw something.
    """
    occupancy = (fused != 0).any(dim=1, keepdim=True).to(fused.dtype)
    valid = torch.ones(fused.shape[0], dtype=torch.bool, device=fused.device)
    return AgentFeatures(bev=fused, grid=grid, valid=valid, occupancy=occupancy)


class MaxFusion(CollabFusion):
    """F-Cooper maxout fusion: element-wise max over the agents that hold data at a cell.

    The zoo's ``fcooper`` / ``max`` applies it to pillar features before the backbone (the original's voxel
    feature fusion) or, as OpenCOOD's re-implementation, to the backbone outputs (``fusion.fcooper_stage``).
    """

    def __init__(self, *, channels: int) -> None:
        super().__init__()
        self.out_channels = channels

    def forward(self, features: torch.Tensor, mask: torch.Tensor, record_len: torch.Tensor) -> torch.Tensor:
        x, m = pad_agents(features, mask, record_len)
        x = x.masked_fill(m <= 0, float("-inf"))
        fused = x.amax(dim=1)
        # Only a cell no agent holds (not even the ego, whose mask is 1) could stay -inf.
        return torch.where(torch.isfinite(fused), fused, torch.zeros_like(fused))


class ConcatFusion(CollabFusion):
    """Concat fusion: ``[ego, max over collaborators]`` -> 1x1 conv + BN + ReLU back to C channels.

    Choice: with a varying number of agents a plain channel concat has no fixed width, so the collaborators
    are max-pooled first (zeros where none holds data); the conv learns how to weigh ego against them.
    """

    def __init__(self, *, channels: int, bn_momentum: float = 0.01) -> None:
        super().__init__()
        self.out_channels = channels
        self.mix = nn.Sequential(
            nn.Conv2d(2 * channels, channels, 1, bias=False), nn.BatchNorm2d(channels, eps=1e-3, momentum=bn_momentum),
            nn.ReLU(inplace=True),
        )

    def forward(self, features: torch.Tensor, mask: torch.Tensor, record_len: torch.Tensor) -> torch.Tensor:
        x, m = pad_agents(features, mask, record_len)
        ego = x[:, 0]
        if x.shape[1] > 1:
            others = x[:, 1:].masked_fill(m[:, 1:] <= 0, float("-inf")).amax(dim=1)
            others = torch.where(torch.isfinite(others), others, torch.zeros_like(others))
        else:
            others = torch.zeros_like(ego)
        return self.mix(torch.cat([ego, others], dim=1))
