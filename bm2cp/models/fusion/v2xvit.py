"""V2X-ViT fusion (Xu et al., ECCV 2022, Sec. 3; OpenCOOD ``v2xvit_basic.py``, ``hmsa.py``, ``mswin.py``,
``split_attn.py``) as a collaborative fusion.

The agents' maps of a sample, already warped into its ego frame by the receiver (the spatial part of the
paper's STCM), are (H, W) maps of C-channel tokens, one per agent.
1. Delay-aware positional encoding (DPE): h_i += Linear(sinusoid(``dpe_ratio`` * dt_i)), dt_i the delay of
   agent i's data in frames (0 for the ego), the sinusoid a 1/sqrt(C)-scaled sin / cos table.
2. ``depth`` layers, each pre-norm: x += HMSA(LN x); x += MSwin(LN x); x += FFN(LN x) (GELU, dropout).
   - HMSA (heterogeneous multi-agent self-attention, per cell across the sample's agents): node type
     tau in {vehicle 0, infrastructure 1} with its own Q, K, V (C -> heads * dim_head) and output projection;
     edge type e = 2 tau_i + tau_j with W^ATT_e, W^MSG_e (heads x dim_head x dim_head):
     att_ij = softmax_j(Q_i W^ATT_e K_j^T / sqrt(dim_head)), out_i = A_tau_i(sum_j att_ij V_j W^MSG_e).
   - MSwin (within each agent's map): one window self-attention branch per window size, each with its own
     heads / head size and a (2w - 1)^2 relative position bias, no shifted windows, merged by split attention
     (global average pool of the branch sum -> Linear, LayerNorm, ReLU -> Linear -> softmax over the branches
     per channel).
3. Output: the ego's slot.

Choices:
- Delay in frames of the dataset (OPV2V, DAIR-V2X and the simulator record at 10 Hz, OpenCOOD's 100 ms
  units); ``dpe_ratio`` 2 is OpenCOOD's ``RTE_ratio`` (table steps of 50 ms). The sinusoid is fixed, as the
  paper describes; OpenCOOD's ``emb.requires_grad = False`` sets a module attribute, leaving its table trained.
- HMSA's key mask is the received mask (0 outside a collaborator's view), the ego's all ones: OpenCOOD's ROI x
  CAV mask. Agents of other samples are padding slots whose keys are always masked. Real infrastructure flags
  and delays come from the batch (``AgentContext``); the BM2CP and HEAL releases (github.com/byzhaoAI/BM2CP,
  github.com/yifanlu0227/HEAL) zero them, which makes every agent a vehicle without delay.
- MSwin: one bias table per branch shared by its heads, as OpenCOOD, started at N(0, 0.02^2) (Swin's init;
  OpenCOOD: N(0, 1)). H and W are zero-padded per branch to multiples of its window, the padded cells masked
  as keys and cropped (OpenCOOD requires divisible maps); split attention pools the real cells only.
- Edge-type matrices start Xavier-uniform per head matrix; all dropouts use ``dropout`` (OpenCOOD: 0.3), drawn
  as :class:`~bm2cp.models.fusion.dropout.Dropout` (torch's distribution, a cheaper mask on the CPU).
"""

from __future__ import annotations

import math
from typing import Sequence

import torch
import torch.nn.functional as F
from torch import nn

from bm2cp.models.fusion.cobevt import FeedForward
from bm2cp.models.fusion.dropout import Dropout
from bm2cp.models.parts import AgentContext, CollabFusion, sample_offsets

#: Node types of HMSA (vehicle, infrastructure); edge types are NUM_TYPES ** 2.
NUM_TYPES = 2


def delay_encoding(position: torch.Tensor, channels: int) -> torch.Tensor:
    """(N,) float positions -> (N, channels) sinusoid (sin on even, cos on odd channels) / sqrt(channels)."""
    div = torch.exp(torch.arange(0, channels, 2, dtype=position.dtype, device=position.device)
                    * (-math.log(10000.0) / channels))
    angle = position[:, None] * div  # (N, ceil(C / 2))
    enc = position.new_zeros((position.shape[0], channels))
    enc[:, 0::2] = torch.sin(angle)
    enc[:, 1::2] = torch.cos(angle[:, : channels // 2])
    return enc / math.sqrt(channels)


def typed_linear(layers: nn.ModuleList, x: torch.Tensor, types: torch.Tensor) -> torch.Tensor:
    """(N, ..., C_in) rows through ``layers[types[n]]`` -> (N, ..., C_out)."""
    present = torch.unique(types).tolist()
    if len(present) == 1:  # one type (every OPV2V sample): no gather / scatter
        return layers[present[0]](x)
    out = None
    for t, layer in enumerate(layers):
        idx = torch.nonzero(types == t, as_tuple=False).reshape(-1)
        if idx.numel() == 0:
            continue
        y = layer(x.index_select(0, idx))
        out = (y.new_zeros((x.shape[0],) + tuple(y.shape[1:])) if out is None else out).index_copy(0, idx, y)
    return out


class HeteroAgentAttention(nn.Module):
    """HMSA: ``forward(x (B, L, H, W, C), keep (B, L, H, W) bool keys, types (B, L) long)`` -> (B, L, H, W, C)."""

    def __init__(self, *, channels: int, heads: int, dim_head: int, dropout: float) -> None:
        super().__init__()
        inner = heads * dim_head
        self.heads, self.dim_head = heads, dim_head
        self.q, self.k, self.v = (nn.ModuleList(nn.Linear(channels, inner) for _ in range(NUM_TYPES))
                                  for _ in range(3))
        self.out = nn.ModuleList(nn.Linear(inner, channels) for _ in range(NUM_TYPES))
        self.w_att = nn.Parameter(torch.empty(NUM_TYPES ** 2, heads, dim_head, dim_head))
        self.w_msg = nn.Parameter(torch.empty(NUM_TYPES ** 2, heads, dim_head, dim_head))
        for w in (self.w_att, self.w_msg):
            for matrix in w.data.view(-1, dim_head, dim_head):
                nn.init.xavier_uniform_(matrix)
        self.drop = Dropout(p=dropout)

    def forward(self, x: torch.Tensor, keep: torch.Tensor, types: torch.Tensor) -> torch.Tensor:
        b, l, h, w, _ = x.shape
        flat, tflat = x.reshape(b * l, h, w, -1), types.reshape(-1)
        q, k, v = (typed_linear(p, flat, tflat).view(b, l, h, w, self.heads, self.dim_head)
                   for p in (self.q, self.k, self.v))
        key_bias = torch.zeros_like(keep, dtype=x.dtype).masked_fill(~keep, float("-inf"))
        key_bias = key_bias.permute(0, 2, 3, 1)[:, None, :, :, None, :]  # (B, 1, H, W, 1, L_j)
        # The edge matrices act on the receiver side, per sender type s present:
        #   Q_i W^ATT_e K_j^T = (Q_i W^ATT_{2 tau_i + s}) K_j^T and
        #   sum_j att_ij V_j W^MSG_e = sum_s (sum_{j: tau_j = s} att_ij V_j) W^MSG_{2 tau_i + s},
        # so every (i, j) product runs once whatever the mix of types (per sender type, not per receiver type).
        # Sums over the few agents j run as a loop of broadcast products: 1.7x faster than einsum's batched
        # L x L matmuls on CPU at the lite size.
        senders = types.t().tolist()  # (L_j, B): the sender type of slot j in each sample
        present = sorted({t for column in senders for t in column})
        qw = {s: torch.einsum("bimpq,bihwmp->bihwmq", self.w_att[NUM_TYPES * types + s], q) for s in present}
        logits = []
        for j, column in enumerate(senders):
            kj = k[:, j:j + 1]
            if len(set(column)) == 1:  # slot j has one type across the batch (always in OPV2V and DAIR)
                logits.append((qw[column[0]] * kj).sum(-1))
            else:
                of_type = (types[:, j] == present[-1])[:, None, None, None, None, None]
                logits.append((torch.where(of_type, qw[present[-1]], qw[present[0]]) * kj).sum(-1))
        att = torch.softmax(torch.stack(logits, dim=-1) / math.sqrt(self.dim_head) + key_bias, dim=-1)
        agg = dict.fromkeys(present, None)  # s -> (B, L_i, H, W, m, d) sum of att_ij V_j over senders of type s
        for j, column in enumerate(senders):
            for s in present:
                if s not in column:
                    continue
                weight = att[..., j:j + 1]
                if len(set(column)) > 1:
                    weight = weight * (types[:, j] == s).to(x.dtype)[:, None, None, None, None, None]
                term = weight * v[:, j:j + 1]
                agg[s] = term if agg[s] is None else agg[s] + term
        out = sum(torch.einsum("bihwmp,bimpc->bihwmc", agg[s], self.w_msg[NUM_TYPES * types + s]) for s in present)
        out = typed_linear(self.out, out.reshape(b * l, h, w, -1), tflat)
        return self.drop(out).view(b, l, h, w, -1)


def relative_index(window: int) -> torch.Tensor:
    """(w^2, w^2) long index into a (2w - 1)^2 table of the row / column offsets of two window cells."""
    coords = torch.stack(torch.meshgrid(torch.arange(window), torch.arange(window), indexing="ij")).flatten(1)
    rel = (coords[:, :, None] - coords[:, None, :]) + window - 1
    return rel[0] * (2 * window - 1) + rel[1]


class WindowAttention(nn.Module):
    """One MSwin branch: ``forward(x (N, H, W, C))`` -> (N, H, W, C), self-attention within w x w windows."""

    def __init__(self, *, channels: int, heads: int, dim_head: int, window: int, dropout: float) -> None:
        super().__init__()
        self.heads, self.dim_head, self.window = heads, dim_head, window
        self.qkv = nn.Linear(channels, 3 * heads * dim_head, bias=False)
        self.bias_table = nn.Parameter(torch.empty((2 * window - 1) ** 2))
        nn.init.trunc_normal_(self.bias_table, std=0.02)
        self.register_buffer("rel_index", relative_index(window), persistent=False)
        self.out = nn.Sequential(nn.Linear(heads * dim_head, channels), Dropout(p=dropout))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        n, h, w, c = x.shape
        p = self.window
        ph, pw = (-h) % p, (-w) % p
        xp = F.pad(x, (0, 0, 0, pw, 0, ph))
        hh, ww = h + ph, w + pw
        tokens = xp.view(n, hh // p, p, ww // p, p, c).permute(0, 1, 3, 2, 4, 5).reshape(-1, p * p, c)
        q, k, v = self.qkv(tokens).view(tokens.shape[0], p * p, 3, self.heads, self.dim_head).permute(2, 0, 3, 1, 4)
        bias = self.bias_table[self.rel_index].to(x.dtype)[None, None]  # (1, 1, w^2, w^2)
        if ph or pw:  # padded cells are never keys (every window keeps a real cell: the padding is < w)
            real = F.pad(x.new_ones((n, h, w)), (0, pw, 0, ph))
            real = real.view(n, hh // p, p, ww // p, p).permute(0, 1, 3, 2, 4).reshape(-1, 1, 1, p * p)
            bias = bias + torch.zeros_like(real).masked_fill(real == 0, float("-inf"))
        o = F.scaled_dot_product_attention(q, k, v, attn_mask=bias)  # scale 1/sqrt(dim_head)
        o = self.out(o.transpose(1, 2).reshape(tokens.shape[0], p * p, -1))
        o = o.view(n, hh // p, ww // p, p, p, c).permute(0, 1, 3, 2, 4, 5).reshape(n, hh, ww, c)
        return o[:, :h, :w]


class MultiScaleWindowAttention(nn.Module):
    """MSwin: branches of :class:`WindowAttention` merged by split attention; (N, H, W, C) -> same."""

    def __init__(self, *, channels: int, windows: Sequence[int], heads: Sequence[int], dim_heads: Sequence[int],
                 dropout: float) -> None:
        super().__init__()
        if not len(windows) == len(heads) == len(dim_heads) >= 1:
            raise ValueError(f"windows {list(windows)}, window_heads {list(heads)} and window_dim_heads "
                             f"{list(dim_heads)} need equal, non-zero lengths")
        self.branches = nn.ModuleList(
            WindowAttention(channels=channels, heads=m, dim_head=d, window=ws, dropout=dropout)
            for ws, m, d in zip(windows, heads, dim_heads)
        )
        self.split = nn.Sequential(nn.Linear(channels, channels, bias=False), nn.LayerNorm(channels), nn.ReLU(),
                                   nn.Linear(channels, len(windows) * channels, bias=False))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        ys = torch.stack([branch(x) for branch in self.branches], dim=1)  # (N, R, H, W, C)
        n, r, _, _, c = ys.shape
        gate = torch.softmax(self.split(ys.sum(dim=1).mean(dim=(1, 2))).view(n, r, c), dim=1)
        return (ys * gate[:, :, None, None, :]).sum(dim=1)


class V2XViTLayer(nn.Module):
    """One pre-norm layer: HMSA, MSwin, FFN, each with its residual (module docstring)."""

    def __init__(self, *, channels: int, heads: int, dim_head: int, windows: Sequence[int],
                 window_heads: Sequence[int], window_dim_heads: Sequence[int], hidden: int, dropout: float) -> None:
        super().__init__()
        self.norm_agents, self.norm_windows = nn.LayerNorm(channels), nn.LayerNorm(channels)
        self.agents = HeteroAgentAttention(channels=channels, heads=heads, dim_head=dim_head, dropout=dropout)
        self.windows = MultiScaleWindowAttention(channels=channels, windows=windows, heads=window_heads,
                                                 dim_heads=window_dim_heads, dropout=dropout)
        self.ffn = FeedForward(channels=channels, hidden=hidden, dropout=dropout)

    def forward(self, x: torch.Tensor, slots: tuple[torch.Tensor, torch.Tensor], size: tuple[int, int],
                keep: torch.Tensor, types: torch.Tensor) -> torch.Tensor:
        """``x`` (A_tot, H, W, C) real agents; ``slots`` their (sample, slot) in the (B, L) = ``size`` padding."""
        padded = x.new_zeros(size + tuple(x.shape[1:])).index_put(slots, self.norm_agents(x))
        x = x + self.agents(padded, keep, types)[slots]
        x = x + self.windows(self.norm_windows(x))
        return self.ffn(x)


class V2XViTFusion(CollabFusion):
    """V2X-ViT fusion: DPE, ``depth`` :class:`V2XViTLayer` s, the ego's slot.

    ``forward(features (A_tot, C, H, W) in each ego frame, mask (A_tot, 1, H, W), record_len (B,), *, context)``
    -> (B, C, H, W); reads ``context.is_infrastructure`` and ``context.time_delay``.
    """

    needs_context = True

    def __init__(self, *, channels: int, depth: int = 3, heads: int = 8, dim_head: int = 32,
                 windows: Sequence[int] = (4, 8, 16), window_heads: Sequence[int] = (16, 8, 4),
                 window_dim_heads: Sequence[int] = (16, 32, 64), ffn_ratio: float = 1.0, dropout: float = 0.3,
                 dpe_ratio: float = 2.0) -> None:
        super().__init__()
        self.out_channels, self.dpe_ratio = channels, dpe_ratio
        self.dpe = nn.Linear(channels, channels)
        hidden = max(1, int(round(channels * ffn_ratio)))
        self.layers = nn.ModuleList(
            V2XViTLayer(channels=channels, heads=heads, dim_head=dim_head, windows=windows, window_heads=window_heads,
                        window_dim_heads=window_dim_heads, hidden=hidden, dropout=dropout)
            for _ in range(depth)
        )

    def forward(self, features: torch.Tensor, mask: torch.Tensor, record_len: torch.Tensor, *,
                context: AgentContext) -> torch.Tensor:
        a, c, h, w = features.shape
        counts = record_len.to(features.device).long()
        b, l = int(counts.numel()), int(counts.max())
        sample = torch.repeat_interleave(torch.arange(b, device=features.device), counts)
        slot = torch.arange(a, device=features.device) - (torch.cumsum(counts, 0) - counts)[sample]
        egos = torch.tensor(sample_offsets(record_len), dtype=torch.long, device=features.device)
        delay = context.time_delay.to(device=features.device, dtype=features.dtype)
        x = features.permute(0, 2, 3, 1) + self.dpe(delay_encoding(self.dpe_ratio * delay, c))[:, None, None, :]
        keys = (mask[:, 0] > 0).index_fill(0, egos, True)  # the ego always holds its own map
        keep = torch.zeros((b, l, h, w), dtype=torch.bool, device=features.device).index_put((sample, slot), keys)
        types = torch.zeros((b, l), dtype=torch.long, device=features.device).index_put(
            (sample, slot), context.is_infrastructure.to(features.device).long())
        for layer in self.layers:
            x = layer(x, (sample, slot), (b, l), keep, types)
        return x.index_select(0, egos).permute(0, 3, 1, 2).contiguous()
