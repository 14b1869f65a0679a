"""What one agent transmits to another: the payload the receiver actually uses, and its size.

Sizes: ``num_elements`` counts every transmitted number (values + indices), ``num_value_elements`` only the
feature values, ``num_nonzero`` the non-zero feature values (the L0 norm ``|F_{i->j}|_0`` of the paper's Comm,
Sec. 4.1: about half of a post-ReLU BEV message is exact zeros), ``num_bytes`` the bytes of values and
indices at their dtypes. The relative pose every method shares (to build the communication graph) is carried
in ``transform`` and counted by none of them: it is a constant 6-number overhead common to all methods.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, Sequence

import torch

MessageKind = Literal["bev", "points", "boxes", "depth", "pose", "request", "match"]


@dataclass
class Message:
    """One transmission from ``sender`` to ``receiver`` (agent indices within their sample, 0 = ego).

    Attributes:
        kind: ``"bev"``, ``"points"``, ``"boxes"``, ``"depth"``, ``"pose"``, ``"request"`` or ``"match"``.
        values: the payload, in the *sender's* frame:
            bev dense (C, ny, nx) or bev sparse (K, C) cell features (with ``indices``);
            points (N, 4) ``x, y, z, intensity``; boxes (K, 8) ``(x, y, z, l, w, h, yaw, score)``;
            depth: (K, ...) values defined by the producer (with ``indices`` when sparse);
            pose: (K, 6) ``(x, y, yaw, var_x, var_y, var_yaw)`` local boxes for pose correction
            (:mod:`bm2cp.models.robust`);
            request: (Q,) the requester's query, sent by the ego to a collaborator (When2com's handshake,
            :mod:`bm2cp.models.comm.when2com`); match: (1,) the collaborator's matching score in reply.
        indices: optional (K,) int64 flat indices of sparse values (bev: ``iy * nx + ix`` on the sender grid).
        shape: the dense shape the sparse values scatter into (bev: ``(C, ny, nx)``); ``()`` when dense.
        transform: optional (4, 4) float32 sender -> receiver LiDAR transform from the shared poses.
        level: the backbone level a bev message's values belong to (:mod:`bm2cp.models.multiscale`; its grid is
            the sender's level-``level`` grid); 0 for every other message. Only the multi-scale fusion's
            shortcut variant sends levels above 0 (dense). Not carried by the runtime codec (which refuses it).
    """

    sender: int
    receiver: int
    kind: MessageKind
    values: torch.Tensor
    indices: torch.Tensor | None = None
    shape: tuple[int, ...] = ()
    transform: torch.Tensor | None = None
    level: int = 0

    def __post_init__(self) -> None:
        if self.indices is not None:
            if self.indices.dim() != 1 or self.indices.shape[0] != self.values.shape[0]:
                raise ValueError(
                    f"sparse message needs (K,) indices for (K, ...) values, got {tuple(self.indices.shape)} "
                    f"and {tuple(self.values.shape)}"
                )
            if not self.shape:
                raise ValueError("a sparse message needs the dense shape it scatters into")

    @property
    def num_value_elements(self) -> int:
        return int(self.values.numel())

    @property
    def num_nonzero(self) -> int:
        """Non-zero entries of ``values`` (L0 norm; indices are addresses, not features, and are not counted)."""
        return int(torch.count_nonzero(self.values))

    @property
    def num_elements(self) -> int:
        return self.num_value_elements + (0 if self.indices is None else int(self.indices.numel()))

    @property
    def num_bytes(self) -> int:
        n = int(self.values.numel()) * int(self.values.element_size())
        if self.indices is not None:
            n += int(self.indices.numel()) * int(self.indices.element_size())
        return n

    @property
    def is_sparse(self) -> bool:
        return self.indices is not None

    def to_dense(self) -> torch.Tensor:
        """A bev message as its (C, ny, nx) map, zeros on unsent cells (differentiable in ``values``)."""
        if self.kind != "bev":
            raise ValueError(f"to_dense is defined for bev messages, not {self.kind!r}")
        if self.indices is None:
            return self.values
        c, ny, nx = self.shape
        dense = self.values.new_zeros((ny * nx, c))
        dense = dense.index_copy(0, self.indices, self.values)
        return dense.t().reshape(c, ny, nx)

    def sent_mask(self) -> torch.Tensor:
        """A bev message's (1, ny, nx) float mask of the cells it carries."""
        if self.kind != "bev":
            raise ValueError(f"sent_mask is defined for bev messages, not {self.kind!r}")
        if self.indices is None:
            return self.values.new_ones((1,) + tuple(self.values.shape[1:]))
        _, ny, nx = self.shape
        m = self.values.new_zeros(ny * nx)
        m[self.indices] = 1.0
        return m.reshape(1, ny, nx)


def pack_bev(
    *,
    sender: int,
    receiver: int,
    features: torch.Tensor,
    mask: torch.Tensor | None,
    transform: torch.Tensor | None = None,
) -> Message:
    """Pack (C, ny, nx) features into a bev message: dense when ``mask`` is None, else the cells where the
    (1, ny, nx) or (ny, nx) ``mask`` is non-zero (values are taken from ``features``, so gradients flow)."""
    if mask is None:
        return Message(sender=sender, receiver=receiver, kind="bev", values=features, transform=transform)
    c, ny, nx = features.shape
    idx = torch.nonzero(mask.reshape(-1) > 0, as_tuple=False).reshape(-1)
    values = features.reshape(c, ny * nx).t().index_select(0, idx)
    return Message(
        sender=sender, receiver=receiver, kind="bev", values=values, indices=idx, shape=(c, ny, nx),
        transform=transform,
    )


def pack_to_ego(
    *,
    bev: torch.Tensor,
    to_ego: torch.Tensor,
    start: int,
    senders: Sequence[int],
    masks: torch.Tensor | None = None,
) -> list[Message]:
    """The bev messages to the ego of one sample, one per sender, in the order of ``senders`` (the one packing
    path of BEV communication: :func:`bm2cp.models.comm.send.send_cells` and When2com call it).

    Args:
        bev: (A_tot, C, ny, nx) every agent's map (own frames).
        to_ego: (A_tot, 4, 4) agent -> its sample's ego transforms; each message carries its row as float32.
        start: the A_tot row of the sample's ego; a sender's index in its sample is ``row - start``.
        senders: the A_tot rows that send.
        masks: (A_tot, 1, ny, nx) cells each agent sends (see :func:`pack_bev`); None sends whole maps.
    """
    return [
        pack_bev(sender=row - start, receiver=0, features=bev[row], mask=None if masks is None else masks[row],
                 transform=to_ego[row].float())
        for row in senders
    ]


def total_nonzero(messages: Sequence[Message]) -> int:
    """Total non-zero transmitted values (L0) of some messages."""
    return sum(m.num_nonzero for m in messages)

