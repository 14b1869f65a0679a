"""The sending side every cell-selecting BEV communication shares: selected cells -> messages to the ego.

A communication (dense, occupied, Where2comm, BM2CP's preference map) only decides which cells of each agent's
map are worth sending; :func:`send_cells` applies the rules they share and packs the messages:

- a sample's ego fuses its whole map and sends nothing to itself (its mask is 1 on every cell);
- a collaborator without valid features (no sensor of the model) has nothing to send: it sends no message, not
  even an empty one (which would still occupy the link with its header), and its mask is 0;
- every other collaborator sends its ego one ``"bev"`` message of its selected cells, possibly none of them,
  in agent order, with its sender -> ego transform as float32 (:func:`~bm2cp.models.comm.message.pack_to_ego`).

When2com chooses whole agents by its handshake (:mod:`bm2cp.models.comm.when2com`) and packs the dense maps of
the agents it keeps with :func:`~bm2cp.models.comm.message.pack_to_ego` itself.
"""

from __future__ import annotations

import torch

from bm2cp.models.comm.message import Message, pack_to_ego
from bm2cp.models.parts import AgentFeatures, CommOutput, sample_offsets


def send_cells(
    features: AgentFeatures,
    *,
    record_len: torch.Tensor,
    to_ego: torch.Tensor,
    selection: torch.Tensor | None = None,
    importance: torch.Tensor | None = None,
) -> CommOutput:
    """The mask and messages of a communication that sends ``selection``.

    Args:
        features: the per-agent maps (own frames) and their ``valid`` flags.
        record_len: (B,) agents per sample.
        to_ego: (A_tot, 4, 4) sender -> ego transforms (one row per agent, sent with its message).
        selection: (A_tot, 1, ny, nx) bool or float, non-zero on the cells each agent would send (ego and invalid
            rows are overridden by the rules above); None: every collaborator sends its whole map, densely.
        importance: passed on as :attr:`CommOutput.importance`.

    Returns:
        :class:`CommOutput` whose ``mask`` (A_tot, 1, ny, nx), in the maps' dtype, is 1 on every ego cell and on
        each valid collaborator's selected cells and 0 elsewhere, and whose ``messages`` are, per sample, those
        of its valid collaborators to its ego.
    """
    bev = features.bev
    a, _, ny, nx = bev.shape
    valid = features.valid.to(device=bev.device, dtype=torch.bool)
    if selection is None:
        mask = valid.to(bev.dtype).view(a, 1, 1, 1).repeat(1, 1, ny, nx)
    else:
        if tuple(selection.shape) != (a, 1, ny, nx):
            raise ValueError(f"selection {tuple(selection.shape)} does not match the maps {(a, 1, ny, nx)}")
        mask = (selection > 0).to(bev.dtype) * valid.to(bev.dtype).view(a, 1, 1, 1)
    offsets = sample_offsets(record_len)
    mask[offsets] = 1.0
    flags = valid.tolist()
    messages: list[list[Message]] = []
    for start, n in zip(offsets, record_len.tolist()):
        senders = [row for row in range(start + 1, start + int(n)) if flags[row]]
        messages.append(pack_to_ego(bev=bev, to_ego=to_ego, start=start, senders=senders,
                                    masks=None if selection is None else mask))
    return CommOutput(mask=mask, messages=messages, importance=importance)
