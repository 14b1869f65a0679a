"""DiscoNet's fusion with matrix-valued edge weights (Li et al., NeurIPS 2021, Sec. 3.2) as a collaborative fusion.

Every agent j of a sample (the ego included) gets one weight per BEV cell from an edge network on its map and
the ego's, both already in the ego frame: ``w_j = ReLU(PixelWeight([F_j; F_0]))``, 1x1 convs ``2C -> 128 -> 32
-> 8 -> 1`` with BatchNorm and ReLU between them ([BM] ``PixelWeightLayer``, [HEAL] ``DiscoFusion``; the field's
final ReLU kept; [BM]: the authors' BM2CP release, github.com/byzhaoAI/BM2CP, ``models/point_pillar_disconet.py``;
[HEAL]: github.com/yifanlu0227/HEAL, ``fuse_modules/fusion_in_one.py``). The weights are normalised over the
agents at each cell, ``A_j = softmax_j(w_j)``, and the fused map is ``F~ = sum_j A_j * F_j``. It is trained with
the task loss plus the distillation of :mod:`bm2cp.models.distill`; communication is dense (every collaborator
sends its whole map).

Frames. The fusion input is already warped into each sample's ego frame (:func:`receive_bev`), so ``F_j`` is
DiscoNet's ``F^_{j->0}``.

Choices (where [BM], [HEAL] and the original, coperception's ``DiscoNet.py``, differ or say nothing):
- The softmax runs over the agents that hold data at the cell: a collaborator's cells outside its view, a
  collaborator that sent nothing (no sensor) and the padding slots of smaller samples get weight 0. [BM] /
  [HEAL] softmax over all N warped maps, so a zero (out-of-view) map takes weight from the ego wherever it
  does not see; the original's agents all cover the same 32 x 32 area. The ego's mask is always 1, so every
  cell has an agent.
- The edge network runs on the real agents only (not on padding slots): its BatchNorm statistics are those
  of the field's per-sample loop.
- The edge network's widths are ``hidden`` (``fusion.disconet.hidden``): the field's 128, 32, 8 at full scale
  (C = 256); scaled by the channel ratio at the lite scale (96 / 256: 48, 12, 3).
"""

from __future__ import annotations

from typing import Sequence

import torch
from torch import nn

from bm2cp.models.fusion.collab import pad_agents
from bm2cp.models.parts import CollabFusion, sample_offsets


class PixelWeightNet(nn.Module):
    """DiscoNet's edge network: (N, 2C, H, W) -> (N, 1, H, W) non-negative per-cell edge logits.

    1x1 conv + BN + ReLU for each of ``hidden``, then a 1x1 conv to one channel and a ReLU ([BM]
    ``PixelWeightLayer``).
    """

    def __init__(self, *, in_channels: int, hidden: Sequence[int], bn_momentum: float = 0.1) -> None:
        super().__init__()
        layers: list[nn.Module] = []
        width = in_channels
        for h in hidden:
            layers += [nn.Conv2d(width, h, 1), nn.BatchNorm2d(h, momentum=bn_momentum), nn.ReLU(inplace=True)]
            width = h
        layers += [nn.Conv2d(width, 1, 1), nn.ReLU()]
        self.net = nn.Sequential(*layers)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.net(x)


class DiscoFusion(CollabFusion):
    """Per-cell edge weights softmaxed over the agents that hold data, weighted sum of their maps.

    ``forward(features (A_tot, C, H, W) in each ego frame, mask (A_tot, 1, H, W), record_len (B,))`` ->
    (B, C, H, W); :meth:`edge_weights` gives the (B, A_max, 1, H, W) weights ``A_j`` it uses.
    """

    def __init__(self, *, channels: int, hidden: Sequence[int] = (128, 32, 8), bn_momentum: float = 0.1) -> None:
        super().__init__()
        if channels < 1 or not hidden or min(hidden) < 1:
            raise ValueError(f"DiscoNet needs positive channels ({channels}) and hidden widths ({list(hidden)})")
        self.out_channels = channels
        self.edge = PixelWeightNet(in_channels=2 * channels, hidden=hidden, bn_momentum=bn_momentum)

    def edge_weights(
        self, features: torch.Tensor, mask: torch.Tensor, record_len: torch.Tensor
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """(B, A_max, 1, H, W) weights (summing to 1 over agents, 0 where an agent holds no data) and the
        (B, A_max, C, H, W) padded maps they weigh."""
        counts = record_len.to(features.device).long()
        sample = torch.repeat_interleave(torch.arange(int(counts.numel()), device=features.device), counts)
        ego = torch.tensor(sample_offsets(record_len), dtype=torch.long, device=features.device)
        logits = self.edge(torch.cat([features, features.index_select(0, ego)[sample]], dim=1))  # [F_j; F_0]
        m = mask.clone()
        m[ego] = 1.0
        x, holds = pad_agents(features, m, record_len)
        w, _ = pad_agents(logits, m, record_len)
        present = holds > 0
        weights = torch.softmax(w.masked_fill(~present, float("-inf")), dim=1)
        # A cell no agent holds cannot occur (the ego holds every cell); the where keeps such a NaN out anyway.
        return torch.where(present, weights, torch.zeros_like(weights)), x

    def forward(self, features: torch.Tensor, mask: torch.Tensor, record_len: torch.Tensor) -> torch.Tensor:
        weights, x = self.edge_weights(features, mask, record_len)
        return (weights * x).sum(dim=1)
