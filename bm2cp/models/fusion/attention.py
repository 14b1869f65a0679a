"""Per-cell multi-head attention across agents (reusable: Where2comm's and BM2CP's collaborative fusion).

At every BEV cell, the ego's feature is the query and every agent holding data at that cell (ego included)
gives a key and a value; learned 1x1-conv projections (q, k, v, out), ``heads`` heads of ``C / heads``
channels, scaled dot-product softmax over the agents, output projection added to the ego feature
(residual). Computed on whole maps, no per-cell loop: channels-last, each 1x1 projection one GEMM over all
cells (the conv weights are kept, so checkpoints are those of 1x1 convs).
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
    ``temperature``: the logits are divided by it (1: scaled dot-product attention).
    """

    def __init__(self, *, channels: int, heads: int = 4, temperature: float = 1.0) -> None:
        super().__init__()
        if channels % heads:
            raise ValueError(f"channels {channels} must be divisible by heads {heads}")
        if not temperature > 0:
            raise ValueError(f"temperature must be > 0, got {temperature}")
        self.channels, self.heads, self.temperature = channels, heads, float(temperature)
        self.q = nn.Conv2d(channels, channels, 1)
        self.k = nn.Conv2d(channels, channels, 1)
        self.v = nn.Conv2d(channels, channels, 1)
        self.out = nn.Conv2d(channels, channels, 1)
        for proj in (self.q, self.k):  # torch.nn.MultiheadAttention's init of its q / k projections
            nn.init.xavier_uniform_(proj.weight)
            nn.init.zeros_(proj.bias)

    def linear(self, conv: nn.Conv2d, x: torch.Tensor) -> torch.Tensor:
        """One of the 1x1 projections applied to channels-last (..., C) cells, as one GEMM (PyTorch runs these 1x1
        convs on its unblocked slow path on CPU)."""
        return F.linear(x, conv.weight.view(conv.out_channels, conv.in_channels), conv.bias)

    def cell_logits(self, x: torch.Tensor, keep: torch.Tensor) -> torch.Tensor:
        """x (..., A, C) agents of each cell (ego first), keep (..., A) bool -> (..., A, heads), -inf where not kept."""
        *lead, a, c = x.shape
        d = c // self.heads
        normed = F.layer_norm(x, (c,), eps=NORM_EPS)
        q = self.linear(self.q, normed[..., 0, :]).view(*lead, 1, self.heads, d)
        k = self.linear(self.k, normed).view(*lead, a, self.heads, d)
        logits = (q * k).sum(dim=-1) / (math.sqrt(d) * self.temperature)
        return logits.masked_fill(~keep[..., None], float("-inf"))

    def mix(self, x: torch.Tensor, keep: torch.Tensor) -> torch.Tensor:
        """x (..., A, C), keep (..., A) -> (..., C): the attention-weighted values, before the output projection."""
        *lead, a, c = x.shape
        weights = torch.softmax(self.cell_logits(x, keep), dim=-2)  # (..., A, heads)
        v = self.linear(self.v, x).view(*lead, a, self.heads, c // self.heads)
        return (weights.unsqueeze(-1) * v).sum(dim=-3).reshape(*lead, c)

    def scores(self, x: torch.Tensor, mask: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        logits = self.cell_logits(x.permute(0, 3, 4, 1, 2), (mask > 0)[:, :, 0].permute(0, 2, 3, 1))
        logits = logits.permute(0, 3, 4, 1, 2)  # (B, A, heads, H, W)
        return logits, torch.softmax(logits, dim=1)

    def forward(self, x: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        cells = x.permute(0, 3, 4, 1, 2)  # (B, H, W, A, C)
        fused = self.mix(cells, (mask > 0)[:, :, 0].permute(0, 2, 3, 1))
        return (cells[..., 0, :] + self.linear(self.out, fused)).permute(0, 3, 1, 2).contiguous()


class AttentionFusion(CollabFusion):
    """Collaborative fusion by :class:`CellAttention` (OpenCOOD ``att`` / Where2comm's fusion).

    Only the cells where some collaborator holds data are attended: at the others the ego's softmax has the ego
    alone (weight exactly 1, the masked agents exactly 0) and the result is ``x_ego + out(v(x_ego))``, with zero
    gradient into the q / k projections, so skipping their attention computes the same values and gradients.
    """

    def __init__(self, *, channels: int, heads: int = 4, temperature: float = 1.0) -> None:
        super().__init__()
        self.out_channels = channels
        self.attention = CellAttention(channels=channels, heads=heads, temperature=temperature)

    def forward(self, features: torch.Tensor, mask: torch.Tensor, record_len: torch.Tensor) -> torch.Tensor:
        a_tot, c, h, w = features.shape
        hw = h * w
        device = features.device
        counts = record_len.to(device).long()
        b, a_max = int(counts.numel()), int(counts.max())
        starts = torch.cumsum(counts, 0) - counts
        sample = torch.repeat_interleave(torch.arange(b, device=device), counts)
        rows = features.permute(0, 2, 3, 1).reshape(a_tot * hw, c)  # channels-last cells of every agent
        held = (mask > 0).reshape(a_tot, hw)
        ego = rows.view(a_tot, hw, c).index_select(0, starts).reshape(b * hw, c)
        att = self.attention
        fused = att.linear(att.v, ego)
        # Cells of sample b where a collaborator holds data: the only ones whose softmax has several agents.
        others = (held & (torch.arange(a_tot, device=device) != starts[sample])[:, None]).to(features.dtype)
        shared = torch.zeros(b, hw, dtype=features.dtype, device=device).index_add_(0, sample, others) > 0
        sel = torch.nonzero(shared.reshape(-1), as_tuple=False).reshape(-1)  # flat b * hw + cell
        if sel.numel():
            sb, cell = torch.div(sel, hw, rounding_mode="floor"), sel % hw
            slot = torch.arange(a_max, device=device)
            real = slot[None, :] < counts[sb][:, None]  # (N, A_max); padding slots read the ego, masked out
            agent = torch.where(real, starts[sb][:, None] + slot[None, :], starts[sb][:, None])
            flat = agent * hw + cell[:, None]
            keep = real & held.reshape(-1)[flat]
            keep[:, 0] = True  # the ego always attends to itself, so the softmax is never empty
            cells = rows.index_select(0, flat.reshape(-1)).view(sel.numel(), a_max, c)
            fused = fused.index_copy(0, sel, att.mix(cells, keep))
        out = ego + att.linear(att.out, fused)
        return out.view(b, h, w, c).permute(0, 3, 1, 2).contiguous()
