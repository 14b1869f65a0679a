"""V2VNet's spatially aware graph neural network (Wang et al., ECCV 2020, Sec. 3.3) as a collaborative fusion.

Every agent of a sample is a node with state ``h_i`` (initially its received BEV map). For K rounds, each node i
receives from every node j (itself included) the message ``m_{j->i} = Conv3x3([h_j; h_i]) * M_j``, where ``M_j``
is j's field-of-view mask, aggregates them by a mean, and updates ``h_i = ConvGRU(input=m_i, hidden=h_i)``.
The output is a per-cell linear layer (1x1 conv) on the ego's final state.

Frames. The fusion input is already warped into each sample's ego frame, so every node state lives on the ego
grid and the warp ``h_j -> frame of i`` is the identity; ``M_j`` is j's received mask (0 outside its view). This
is OpenCOOD's V2VNet with ``proj_first`` (``models/fuse_modules/v2v_fuse.py``), whose pairwise transforms are identities
and whose node states, as here, cover only the ego's range.

Choices (faithful to the paper where OpenCOOD departs from it):
- A true ConvGRU (Ballas et al. 2016): ``h_i`` is the hidden state and ``m_i`` the input, as the paper; OpenCOOD
  feeds ``[h_i; m_i]`` as input with a zero hidden state, which makes its GRU a gated feed-forward layer.
- Messages are masked by the sender's view (paper: "masked to the overlapping field of view"); OpenCOOD with
  ``proj_first`` masks nothing. No compression and no time-delay input (delay 0), as BM2CP's comparison.
- Mean aggregation over the senders that see the cell, the receiver included: ``sum_j M_j m_{j->i} / sum_j M_j``.
  OpenCOOD divides by the sample's agent count N, so a cell only the ego sees gets its message scaled by 1/N;
  the masked mean keeps it independent of how many collaborators are present. (BM2CP's DAIR config uses max.)

Computation. The message conv is linear, so with its weight split into the sender half ``W_s`` and the receiver
half ``W_r``: ``mean_j M_j (W_s h_j + W_r h_i + b) = [sum_j M_j W_s h_j / sum_j M_j] + W_r h_i + b`` wherever some
sender sees the cell, which is everywhere (the ego's mask is all ones). This is exact and costs 2N convs per
round instead of N^2. The last round updates only the ego, the only state read afterwards. There is no padding:
samples are summed with ``index_add`` over their own agents, so agents of other samples never mix in.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from bm2cp.models.parts import CollabFusion, sample_offsets


class ConvGRUCell(nn.Module):
    """Convolutional GRU (Ballas et al. 2016; OpenCOOD's ``ConvGRUCell``).

    ``forward(x (N, C_in, H, W), h (N, C_h, H, W))`` -> (N, C_h, H, W):
    ``r, z = sigmoid(W_g [x; h])``, ``c = tanh(W_c [x; r h])``, ``h' = (1 - z) h + z c``.
    """

    def __init__(self, *, input_channels: int, hidden_channels: int, kernel: int = 3) -> None:
        super().__init__()
        self.gates = nn.Conv2d(input_channels + hidden_channels, 2 * hidden_channels, kernel, padding=kernel // 2)
        self.candidate = nn.Conv2d(input_channels + hidden_channels, hidden_channels, kernel, padding=kernel // 2)

    def forward(self, x: torch.Tensor, h: torch.Tensor) -> torch.Tensor:
        reset, update = torch.sigmoid(self.gates(torch.cat([x, h], dim=1))).chunk(2, dim=1)
        cand = torch.tanh(self.candidate(torch.cat([x, reset * h], dim=1)))
        return (1.0 - update) * h + update * cand


class V2VNetFusion(CollabFusion):
    """V2VNet GNN fusion: ``rounds`` K of masked mean messages and ConvGRU updates, then a per-cell linear.

    ``forward(features (A_tot, C, H, W) in each ego frame, mask (A_tot, 1, H, W), record_len (B,))`` ->
    (B, C, H, W); the ego's mask is taken as all ones (it needs no link to itself).
    """

    def __init__(self, *, channels: int, rounds: int = 2, kernel: int = 3) -> None:
        super().__init__()
        if rounds < 1 or kernel % 2 == 0:
            raise ValueError(f"V2VNet needs rounds >= 1 (got {rounds}) and an odd kernel (got {kernel})")
        self.out_channels, self.rounds = channels, rounds
        self.message = nn.Conv2d(2 * channels, channels, kernel, padding=kernel // 2)  # input [h_j; h_i]
        self.gru = ConvGRUCell(input_channels=channels, hidden_channels=channels, kernel=kernel)
        self.out = nn.Conv2d(channels, channels, 1)

    def _sender_term(self, h: torch.Tensor) -> torch.Tensor:
        c = self.out_channels
        return F.conv2d(h, self.message.weight[:, :c], padding=self.message.padding)

    def _receiver_term(self, h: torch.Tensor) -> torch.Tensor:
        c = self.out_channels
        return F.conv2d(h, self.message.weight[:, c:], self.message.bias, padding=self.message.padding)

    def forward(self, features: torch.Tensor, mask: torch.Tensor, record_len: torch.Tensor) -> torch.Tensor:
        counts = record_len.to(features.device).long()
        b = int(counts.numel())
        sample = torch.repeat_interleave(torch.arange(b, device=features.device), counts)  # (A_tot,)
        ego = torch.tensor(sample_offsets(record_len), dtype=torch.long, device=features.device)
        m = mask.clone()
        m[ego] = 1.0
        seen = m.new_zeros((b,) + tuple(m.shape[1:])).index_add(0, sample, m)  # (B, 1, H, W) >= 1
        h = features
        for r in range(self.rounds):
            sent = self._sender_term(h) * m
            mean_sent = h.new_zeros((b,) + tuple(h.shape[1:])).index_add(0, sample, sent) / seen
            if r < self.rounds - 1:
                h = self.gru(mean_sent[sample] + self._receiver_term(h), h)
            else:  # only the ego's final state is read
                h_ego = h.index_select(0, ego)
                h = self.gru(mean_sent + self._receiver_term(h_ego), h_ego)
        return self.out(h)
