"""The messages of a multi-scale collaboration (:mod:`bm2cp.models.multiscale`).

What crosses the link is level 0, the first backbone stage's output, on the cells the communication selected;
a receiver computes the coarser levels from it. The sizes of a :class:`~bm2cp.models.comm.message.Message`
then count exactly what the fusion uses.

- :func:`carry_level0`: a communication selects its cells on the map it scores (an agent's full map, for an
  importance head of its own) and packs them with :func:`~bm2cp.models.comm.send.send_cells`; its messages
  are re-packed here with the same cells (same indices, sender, receiver and transform) of the level-0 maps.
- :func:`upper_level_messages`: the releases' shortcut (``fusion.multiscale_shortcut``): every sender of a
  level-0 message also sends its dense level ``l`` maps (computed from its unmasked map), one message per level
  with :attr:`Message.level` ``= l``. They are perception payload and counted as any bev message.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Sequence

import torch

from bm2cp.models.comm.message import Message
from bm2cp.models.parts import sample_offsets


def with_values(message: Message, bev: torch.Tensor) -> Message:
    """``message`` (bev, level 0) carrying the same cells of ``bev`` (C, ny, nx), the sender's map on the same
    grid: dense stays dense, sparse keeps its indices (values taken from ``bev``, so gradients flow)."""
    if message.indices is None:
        if tuple(message.values.shape[1:]) != tuple(bev.shape[1:]):
            raise ValueError(f"dense message {tuple(message.values.shape)} and map {tuple(bev.shape)} differ in grid")
        return replace(message, values=bev)
    c, ny, nx = bev.shape
    if tuple(message.shape[1:]) != (ny, nx):
        raise ValueError(f"message grid {message.shape[1:]} and map grid {(ny, nx)} differ")
    values = bev.reshape(c, ny * nx).t().index_select(0, message.indices)
    return replace(message, values=values, shape=(c, ny, nx))


def carry_level0(messages: list[list[Message]], level0: torch.Tensor, record_len: torch.Tensor) -> list[list[Message]]:
    """Per sample, its messages with every bev message re-packed from ``level0`` (A_tot, C_0, ny, nx), the
    senders' level-0 maps (own frames); other kinds unchanged."""
    out = []
    for start, msgs in zip(sample_offsets(record_len), messages):
        out.append([with_values(m, level0[start + m.sender]) if m.kind == "bev" else m for m in msgs])
    return out


def upper_level_messages(
    messages: list[list[Message]], levels: Sequence[torch.Tensor], record_len: torch.Tensor
) -> list[list[Message]]:
    """Per sample, for each level-0 bev message of ``messages``, dense messages of the same sender to the same
    receiver (and transform) with its levels 1 .. L-1 (``levels[l]``: (A_tot, C_l, ny_l, nx_l), own frames)."""
    out = []
    for start, msgs in zip(sample_offsets(record_len), messages):
        out.append([
            Message(sender=m.sender, receiver=m.receiver, kind="bev", values=levels[l][start + m.sender],
                    transform=m.transform, level=l)
            for m in msgs if m.kind == "bev" and m.level == 0 for l in range(1, len(levels))
        ])
    return out
