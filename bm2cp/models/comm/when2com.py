"""When2com's handshake communication (Liu et al., CVPR 2020, Sec. 3; GT-RIPL/MultiAgentPerception
``MIMOcom``; OpenCOOD-style version: the BM2CP release's ``models/when2com_modules/when2com.py``, the same code as
HEAL's ``fuse_modules/when2com_fuse.py``).

Key / query generation: every agent encodes *its own* map (its own frame: the original computes keys on each
agent's own observation, and a key never leaves its agent) with conv3x3-BN-ReLU layers (``encoder_channels``,
``encoder_strides``; OpenCOOD: 512, 256, 256 s2, 256, 256 s2), flattens it and runs the key MLP (Linear-ReLU
layers of ``mlp_hidden`` then ``key_size``; OpenCOOD ``km_generator``: 256, 128, key 256). The ego alone runs
the query MLP (same hidden sizes, ``query_size`` 32).

Handshake per sample (only the ego requests, as in the OpenCOOD-style version):
1. request: the ego sends its query q_0 (``query_size`` floats) to each collaborator with features;
2. match: collaborator j scores s_j = k_j^T W q_0 on its side ("general" attention, W = Linear(query -> key),
   weights shared by all agents, no scaling, as ``MIMOGeneralDotProductAttention``) and answers the scalar s_j;
   the ego scores its own key locally;
3. select: a = softmax of the scores over the sample's agents with features, the ego included. Training is
   soft: every collaborator sends its full map and a stays differentiable (trained by the task loss only).
   At test time a_j <= ``prune_threshold`` (0.2, the original's ``activated_select``) is set to 0, the ego's own
   weight included and without renormalising (as the original), and only the collaborators whose weight
   survives send their full (dense) BEV map.
The weights reach the fusion (:class:`~bm2cp.models.fusion.when2com.When2comFusion`, F~ = sum_j a_j F^_j) as
``CommOutput.agent_weights``. Every step is a :class:`~bm2cp.models.comm.message.Message` (``request`` from
the ego, ``match`` and ``bev`` from collaborators) and is counted as communication; keys are never sent.
Choice: the ego's decision reaches a selected collaborator as the link's acknowledgement, a control bit that
is counted by no method (like the shared pose). The flatten size of the MLPs is derived from the map shape
(OpenCOOD hard-codes H/4 x W/4, which breaks on odd sizes: 50 -> 13, not 12).
"""

from __future__ import annotations

from typing import Sequence

import torch
from torch import nn

from bm2cp.models.comm.message import Message, pack_to_ego
from bm2cp.models.parts import AgentFeatures, CommOutput, Communication, sample_offsets


def mlp(in_features: int, hidden: Sequence[int], out_features: int) -> nn.Sequential:
    """Linear-ReLU layers of widths ``hidden``, then a Linear to ``out_features`` (``km_generator``)."""
    layers: list[nn.Module] = []
    for width in hidden:
        layers += [nn.Linear(in_features, width), nn.ReLU(inplace=True)]
        in_features = width
    return nn.Sequential(*layers, nn.Linear(in_features, out_features))


class When2comCommunication(Communication):
    """Request / match / select handshake with learned keys and queries (module docstring).

    Args:
        channels: channels C of the agents' maps; map_shape: their (ny, nx), which fixes the flatten size.
        query_size, key_size: sizes of the ego's query and of every agent's key.
        mlp_hidden: hidden widths of the key and query MLPs.
        encoder_channels, encoder_strides: the conv3x3-BN-ReLU encoder before the MLPs, one entry per layer.
        prune_threshold: test-time link pruning, weights <= it become 0 (in [0, 1)).
        bn_momentum: momentum of the encoder's BatchNorms.
    """

    needs_confidence = False

    def __init__(
        self, *, channels: int, map_shape: tuple[int, int], query_size: int = 32, key_size: int = 256,
        mlp_hidden: Sequence[int] = (256, 128), encoder_channels: Sequence[int] = (512, 256, 256, 256, 256),
        encoder_strides: Sequence[int] = (1, 1, 2, 1, 2), prune_threshold: float = 0.2, bn_momentum: float = 0.01,
    ) -> None:
        super().__init__()
        if len(encoder_channels) != len(encoder_strides):
            raise ValueError(f"encoder_channels {list(encoder_channels)} and encoder_strides "
                             f"{list(encoder_strides)} need equal lengths")
        if min([query_size, key_size, *mlp_hidden, *encoder_channels, *encoder_strides]) < 1:
            raise ValueError("When2com sizes and strides must be positive")
        if not 0.0 <= prune_threshold < 1.0:
            raise ValueError(f"prune_threshold {prune_threshold} must be in [0, 1)")
        self.prune_threshold = prune_threshold
        layers: list[nn.Module] = []
        c, (h, w) = channels, map_shape
        for c_out, stride in zip(encoder_channels, encoder_strides):
            layers += [nn.Conv2d(c, c_out, 3, stride=stride, padding=1, bias=False),
                       nn.BatchNorm2d(c_out, eps=1e-3, momentum=bn_momentum), nn.ReLU(inplace=True)]
            c, h, w = c_out, (h - 1) // stride + 1, (w - 1) // stride + 1  # 3x3 conv, padding 1
        self.encoder = nn.Sequential(*layers)
        self.code_size = c * h * w
        self.key_net = mlp(self.code_size, mlp_hidden, key_size)
        self.query_net = mlp(self.code_size, mlp_hidden, query_size)
        self.general = nn.Linear(query_size, key_size)  # W of s_j = k_j^T W q_0

    def match(self, key: torch.Tensor, query: torch.Tensor) -> torch.Tensor:
        """() score k^T W q of one (key_size,) key against one received (query_size,) query."""
        return torch.dot(key, self.general(query))

    def forward(
        self,
        features: AgentFeatures,
        *,
        record_len: torch.Tensor,
        to_ego: torch.Tensor,
        confidence: torch.Tensor | None = None,
    ) -> CommOutput:
        bev = features.bev
        a, _, ny, nx = bev.shape
        offsets = sample_offsets(record_len)
        code = self.encoder(bev).flatten(1)  # every agent on its own map, own frame
        keys = self.key_net(code)  # (A_tot, key_size), kept by each agent
        queries = self.query_net(code[offsets])  # (B, query_size), the egos only
        valid = features.valid.tolist()
        weights = bev.new_zeros(a)
        mask = bev.new_zeros((a, 1, ny, nx))
        messages: list[list[Message]] = []
        for b, (start, n) in enumerate(zip(offsets, record_len.tolist())):
            sent: list[Message] = []
            rows, scores = [start], [self.match(keys[start], queries[b])]
            for j in range(1, int(n)):
                if not valid[start + j]:
                    continue  # no features: takes no part in the handshake
                request = Message(sender=0, receiver=j, kind="request", values=queries[b])
                reply = Message(sender=j, receiver=0, kind="match",
                                values=self.match(keys[start + j], request.values).view(1))
                sent += [request, reply]
                rows.append(start + j)
                scores.append(reply.values[0])
            att = torch.softmax(torch.stack(scores), dim=0)
            if not self.training:
                att = att * (att > self.prune_threshold).to(att.dtype)
            weights = weights.index_copy(0, torch.tensor(rows, device=bev.device), att)
            mask[start] = 1.0
            kept = att.detach().tolist()
            senders = [row for row, weight in zip(rows[1:], kept[1:]) if self.training or weight > 0]
            sent += pack_to_ego(bev=bev, to_ego=to_ego, start=start, senders=senders)
            mask[senders] = 1.0
            messages.append(sent)
        return CommOutput(mask=mask, messages=messages, agent_weights=weights)
