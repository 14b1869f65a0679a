"""CoBEVT's fused axial attention (Xu et al., CoRL 2022, Sec. 3; OpenCOOD ``SwapFusionEncoder``) as a
collaborative fusion.

The agents' maps of a sample, already in its ego frame, form a (A, H, W) volume of C-channel tokens. Each of
``depth`` blocks runs
1. 3D local window attention: the tokens of a P x P window of cells over all A agents (A P^2 tokens) attend to
   each other: pre-norm multi-head self-attention (``C / dim_head`` heads, no qkv bias) with a learned 3D
   relative position bias of (2L - 1)(2P - 1)^2 entries per head, keys of absent data set to -inf, residual;
   then a pre-norm FFN (Linear, GELU, dropout, Linear, dropout) with its residual (every dropout a
   :class:`~bm2cp.models.fusion.dropout.Dropout`: torch's distribution, a cheaper mask on the CPU);
2. 3D global grid attention: the same on a dilated P x P grid (cells ``H/P`` and ``W/P`` apart), which mixes
   the whole map in one step.
The head is the mean over the sample's agents, then LayerNorm and Linear (per cell).

Choices (relative to OpenCOOD's ``swap_fusion_modules.py``):
- Key mask per agent and cell: the received mask (0 outside a collaborator's view), the ego's all ones; as
  OpenCOOD's ROI / CAV mask. Agents of other samples are padding slots whose keys are always masked.
- The head averages the agents present in the sample (any received cell; the ego always), not OpenCOOD's L = 5
  zero-padded slots: those slots are non-zero after attention, so OpenCOOD's mean depends on how many slots are
  padding, and here it would depend on the largest sample of the batch.
- H and W are zero-padded at the end to multiples of P, the padded cells masked as keys and cropped from the
  output (OpenCOOD requires divisible maps instead). Every window and grid group keeps a real cell (the padding
  is < P), so no softmax row is empty.
- The relative position table has ``max_agents`` L agent offsets (OpenCOOD's ``agent_size`` = ``max_cav``); a
  sample with A <= L agents uses its first A P^2 rows. It starts at N(0, 0.02^2) (Swin's init; OpenCOOD's
  ``nn.Embedding`` starts at N(0, 1)).
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from bm2cp.models.fusion.collab import pad_agents
from bm2cp.models.fusion.dropout import Dropout
from bm2cp.models.parts import CollabFusion


def relative_position_index(agents: int, window: int) -> torch.Tensor:
    """(L P^2, L P^2) long index into a (2L - 1)(2P - 1)^2 table; tokens ordered (agent, row, column)."""
    coords = torch.stack(torch.meshgrid(torch.arange(agents), torch.arange(window), torch.arange(window),
                                        indexing="ij")).flatten(1)  # (3, L P^2)
    rel = (coords[:, :, None] - coords[:, None, :]).permute(1, 2, 0)
    rel = rel + torch.tensor([agents - 1, window - 1, window - 1])
    side = 2 * window - 1
    return rel[..., 0] * side * side + rel[..., 1] * side + rel[..., 2]


def partition(x: torch.Tensor, window: int, *, dilated: bool) -> torch.Tensor:
    """(B, A, H, W, C) -> (B (H/P) (W/P), A P^2, C) tokens of local windows or of dilated grid groups."""
    b, a, h, w, c = x.shape
    p = window
    if dilated:  # cell row = i * (H/P) + y: group (y, x), position (i, j) in the group
        t = x.reshape(b, a, p, h // p, p, w // p, c).permute(0, 3, 5, 1, 2, 4, 6)
    else:  # cell row = y * P + i: window (y, x), position (i, j) in the window
        t = x.reshape(b, a, h // p, p, w // p, p, c).permute(0, 2, 4, 1, 3, 5, 6)
    return t.reshape(-1, a * p * p, c)


def merge(t: torch.Tensor, shape: torch.Size, window: int, *, dilated: bool) -> torch.Tensor:
    """Inverse of :func:`partition` for a (B, A, H, W, C) ``shape``."""
    b, a, h, w, c = shape
    p = window
    t = t.reshape(b, h // p, w // p, a, p, p, c)
    order = (0, 3, 4, 1, 5, 2, 6) if dilated else (0, 3, 1, 4, 2, 5, 6)
    return t.permute(*order).reshape(shape)


class WindowAttention3D(nn.Module):
    """Pre-norm MHSA with 3D relative position bias and key masking, plus residual.

    ``forward(tokens (N, n, C), keep (N, n) bool)`` with ``n = A P^2`` tokens ordered (agent, row, column),
    A <= ``max_agents``; keys with ``keep = False`` get -inf. Returns (N, n, C).
    """

    def __init__(self, *, channels: int, dim_head: int, window: int, max_agents: int, dropout: float) -> None:
        super().__init__()
        if channels % dim_head:
            raise ValueError(f"channels {channels} must be divisible by dim_head {dim_head}")
        self.heads, self.window, self.max_agents = channels // dim_head, window, max_agents
        self.norm = nn.LayerNorm(channels)
        self.qkv = nn.Linear(channels, 3 * channels, bias=False)
        self.proj = nn.Sequential(nn.Linear(channels, channels, bias=False), Dropout(p=dropout))
        self.bias_table = nn.Parameter(torch.empty((2 * max_agents - 1) * (2 * window - 1) ** 2, self.heads))
        nn.init.trunc_normal_(self.bias_table, std=0.02)
        self.register_buffer("rel_index", relative_position_index(max_agents, window), persistent=False)

    def forward(self, tokens: torch.Tensor, keep: torch.Tensor) -> torch.Tensor:
        n_win, n, c = tokens.shape
        if n > self.rel_index.shape[0]:
            raise ValueError(f"{n // self.window ** 2} agents exceed max_agents {self.max_agents}")
        q, k, v = self.qkv(self.norm(tokens)).view(n_win, n, 3, self.heads, c // self.heads).permute(2, 0, 3, 1, 4)
        bias = self.bias_table[self.rel_index[:n, :n]].permute(2, 0, 1)  # (heads, n, n)
        key_bias = torch.zeros_like(keep, dtype=tokens.dtype).masked_fill(~keep, float("-inf"))
        attn_bias = bias.unsqueeze(0) + key_bias[:, None, None, :]
        out = F.scaled_dot_product_attention(q, k, v, attn_mask=attn_bias)  # scale 1/sqrt(dim_head)
        return tokens + self.proj(out.transpose(1, 2).reshape(n_win, n, c))


class FeedForward(nn.Module):
    """Pre-norm FFN with residual: ``x + Drop(Linear(Drop(GELU(Linear(LN x)))))`` on (..., C)."""

    def __init__(self, *, channels: int, hidden: int, dropout: float) -> None:
        super().__init__()
        self.net = nn.Sequential(nn.LayerNorm(channels), nn.Linear(channels, hidden), nn.GELU(), Dropout(p=dropout),
                                 nn.Linear(hidden, channels), Dropout(p=dropout))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return x + self.net(x)


class SwapFusionBlock(nn.Module):
    """Local window attention + FFN, then dilated grid attention + FFN, on (B, A, H, W, C) with (B, A, H, W)
    key mask; H and W divisible by the window."""

    def __init__(self, *, channels: int, dim_head: int, window: int, max_agents: int, hidden: int,
                 dropout: float) -> None:
        super().__init__()
        self.window = window
        att = dict(channels=channels, dim_head=dim_head, window=window, max_agents=max_agents, dropout=dropout)
        self.local_attention, self.grid_attention = WindowAttention3D(**att), WindowAttention3D(**att)
        self.local_ffn = FeedForward(channels=channels, hidden=hidden, dropout=dropout)
        self.grid_ffn = FeedForward(channels=channels, hidden=hidden, dropout=dropout)

    def forward(self, x: torch.Tensor, keep: torch.Tensor) -> torch.Tensor:
        for dilated, attention, ffn in ((False, self.local_attention, self.local_ffn),
                                        (True, self.grid_attention, self.grid_ffn)):
            t = partition(x, self.window, dilated=dilated)
            k = partition(keep.unsqueeze(-1), self.window, dilated=dilated).squeeze(-1)
            x = merge(ffn(attention(t, k)), x.shape, self.window, dilated=dilated)
        return x


class CoBEVTFusion(CollabFusion):
    """CoBEVT fusion (SwapFusionEncoder): ``depth`` swap blocks, mean over present agents, LayerNorm, Linear.

    ``forward(features (A_tot, C, H, W) in each ego frame, mask (A_tot, 1, H, W), record_len (B,))`` ->
    (B, C, H, W); the ego's mask is taken as all ones.
    """

    def __init__(self, *, channels: int, depth: int = 3, window: int = 4, dim_head: int = 32,
                 ffn_ratio: float = 1.0, dropout: float = 0.1, max_agents: int = 5) -> None:
        super().__init__()
        self.out_channels, self.window = channels, window
        hidden = max(1, int(round(channels * ffn_ratio)))
        self.blocks = nn.ModuleList(
            SwapFusionBlock(channels=channels, dim_head=dim_head, window=window, max_agents=max_agents,
                            hidden=hidden, dropout=dropout)
            for _ in range(depth)
        )
        self.norm = nn.LayerNorm(channels)
        self.out = nn.Linear(channels, channels)

    def forward(self, features: torch.Tensor, mask: torch.Tensor, record_len: torch.Tensor) -> torch.Tensor:
        x, m = pad_agents(features, mask, record_len)  # (B, A, C, H, W), (B, A, 1, H, W)
        m = m.clone()
        m[:, 0] = 1.0
        b, a, c, h, w = x.shape
        p = self.window
        pad_h, pad_w = (-h) % p, (-w) % p
        x = F.pad(x.permute(0, 1, 3, 4, 2), (0, 0, 0, pad_w, 0, pad_h))  # (B, A, H', W', C)
        keep = F.pad(m[:, :, 0] > 0, (0, pad_w, 0, pad_h))  # padded cells are never keys
        for block in self.blocks:
            x = block(x, keep)
        present = (m.flatten(2).amax(dim=2) > 0).to(x.dtype)  # (B, A); the ego always
        fused = (x * present[:, :, None, None, None]).sum(dim=1) / present.sum(dim=1)[:, None, None, None]
        return self.out(self.norm(fused[:, :h, :w])).permute(0, 3, 1, 2).contiguous()
