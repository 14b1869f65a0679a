"""Per-cell multi-head attention across agents (reusable: Where2comm's and BM2CP's collaborative fusion).

At every BEV cell, the ego's feature is the query and every agent holding data at that cell (ego included)
gives a key and a value; learned 1x1-conv projections (q, k, v, out), ``heads`` heads of ``C / heads``
channels, scaled dot-product softmax over the agents, output projection added to the ego feature
(residual). Computed on maps directly (1x1 convs), no per-cell loop.
Choice: the ego queries and the result is the ego's fused cell, as OpenCOOD's AttFusion keeps only the
ego's output of the agents' self-attention; unlike the BM2CP release (single-head, parameter-free), this
attention has learned projections and several heads.
Choice: the q / k inputs are layer-normalised over the channels of each cell (pre-norm, as the attention
blocks of V2X-ViT and CoBEVT), without affine parameters (a per-channel scale and shift before a linear
projection is absorbed by it). On raw post-ReLU backbone features the logits scale with the square of the
feature magnitude: at the lite scale (cell norm ~3-4 over 96 channels) they start with a spread of ~0.2
between agents, the softmax is about uniform and the q / k gradients are 10-70x smaller than the values'
(``experiments/attention_probe.py``), so the weights stay near "ego + mean". Normalised, the logits do not
depend on the feature scale, and the q / k projections start as ``torch.nn.MultiheadAttention``'s
(Xavier-uniform, zero bias), so on normalised inputs the logits start with unit spread. The values stay raw,
so the fused map keeps the backbone's magnitudes.
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn

from bm2cp.models.fusion.collab import pad_agents
from bm2cp.models.parts import CollabFusion

#: LayerNorm epsilon of the q / k inputs (PyTorch's default); an all-zero cell normalises to zeros.
NORM_EPS = 1e-5


def channel_norm(x: torch.Tensor) -> torch.Tensor:
    """(N, C, H, W) -> same, each cell's C channels normalised to zero mean and unit variance (LayerNorm)."""
    return F.layer_norm(x.movedim(1, -1), (x.shape[1],), eps=NORM_EPS).movedim(-1, 1)


class CellAttention(nn.Module):
    """Ego-query attention over agents at each cell.

    ``forward(x, mask)``: ``x`` (B, A, C, H, W) agent maps in the ego frame with the ego at index 0, ``mask``
    (B, A, 1, H, W) > 0 where agent a holds data (the ego's must be all ones); returns (B, C, H, W).
    ``scores(x, mask)``: the (B, A, heads, H, W) logits (-inf where masked) and their softmax over agents.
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
        for proj in (self.q, self.k):  # torch.nn.MultiheadAttention's init of its q / k projections
            nn.init.xavier_uniform_(proj.weight)
            nn.init.zeros_(proj.bias)

    def scores(self, x: torch.Tensor, mask: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        b, a, c, h, w = x.shape
        d = c // self.heads
        normed = channel_norm(x.reshape(b * a, c, h, w))
        q = self.q(normed.view(b, a, c, h, w)[:, 0]).view(b, 1, self.heads, d, h, w)
        k = self.k(normed).view(b, a, self.heads, d, h, w)
        logits = (q * k).sum(dim=3) / math.sqrt(d)  # (B, A, heads, H, W)
        logits = logits.masked_fill(mask <= 0, float("-inf"))
        return logits, torch.softmax(logits, dim=1)

    def forward(self, x: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        b, a, c, h, w = x.shape
        _, weights = self.scores(x, mask)
        v = self.v(x.reshape(b * a, c, h, w)).view(b, a, self.heads, c // self.heads, h, w)
        fused = (weights.unsqueeze(3) * v).sum(dim=1).reshape(b, c, h, w)
        return x[:, 0] + self.out(fused)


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
