"""Per-cell multi-head attention across agents (reusable: Where2comm's and BM2CP's collaborative fusion).

At every BEV cell, the ego's feature is the query and every agent holding data at that cell (ego included)
gives a key and a value; learned 1x1-conv projections (q, k, v, out), ``heads`` heads of ``C / heads``
channels, scaled dot-product softmax over the agents, output projection added to the ego feature
(residual). Computed on maps directly (1x1 convs), no per-cell loop.
Choice: the ego queries and the result is the ego's fused cell, as OpenCOOD's AttFusion keeps only the
ego's output of the agents' self-attention; unlike the BM2CP release (single-head, parameter-free), this
attention has learned projections and several heads.
"""

from __future__ import annotations

import math

import torch
from torch import nn

from bm2cp.models.fusion.collab import pad_agents
from bm2cp.models.parts import CollabFusion


class CellAttention(nn.Module):
    """Ego-query attention over agents at each cell.

    ``forward(x, mask)``: ``x`` (B, A, C, H, W) agent maps in the ego frame with the ego at index 0, ``mask``
    (B, A, 1, H, W) > 0 where agent a holds data (the ego's must be all ones); returns (B, C, H, W).
    """

    def __init__(self, *, channels: int, heads: int = 4) -> None:
        super().__init__()
        if channels % heads:
            raise ValueError(f"channels {channels} must be divisible by heads {heads}")
        self.channels, self.heads = channels, heads
        self.q = nn.Conv2d(channels, channels, 1)
        self.k = nn.Conv2d(channels, channels, 1)
        self.v = nn.Conv2d(channels, channels, 1)
        self.out = nn.Conv2d(channels, channels, 1)

    def forward(self, x: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        b, a, c, h, w = x.shape
        d = c // self.heads
        ego = x[:, 0]
        flat = x.reshape(b * a, c, h, w)
        q = self.q(ego).view(b, 1, self.heads, d, h, w)
        k = self.k(flat).view(b, a, self.heads, d, h, w)
        v = self.v(flat).view(b, a, self.heads, d, h, w)
        logits = (q * k).sum(dim=3) / math.sqrt(d)  # (B, A, heads, H, W)
        logits = logits.masked_fill(mask <= 0, float("-inf"))
        weights = torch.softmax(logits, dim=1)
        fused = (weights.unsqueeze(3) * v).sum(dim=1).reshape(b, c, h, w)
        return ego + self.out(fused)


class AttentionFusion(CollabFusion):
    """Collaborative fusion by :class:`CellAttention` (OpenCOOD ``att`` / Where2comm's fusion)."""

    def __init__(self, *, channels: int, heads: int = 4) -> None:
        super().__init__()
        self.out_channels = channels
        self.attention = CellAttention(channels=channels, heads=heads)

    def forward(self, features: torch.Tensor, mask: torch.Tensor, record_len: torch.Tensor) -> torch.Tensor:
        x, m = pad_agents(features, mask, record_len)
        m = m.clone()
        m[:, 0] = 1.0  # the ego always attends to itself, so the softmax is never empty
        return self.attention(x, m)
