"""Occupied-cell communication: each collaborator sends the cells its sensor saw, as a sparse bev message.

F-Cooper's voxel feature fusion (Chen et al., SEC 2019, VFF) exchanges the features of non-empty voxels; on
a pillar grid these are the non-empty pillars (``AgentFeatures.occupancy > 0``). An empty pillar's feature is
zero, so the receiver's scattered map equals the sender's dense one and only the volume differs from
:class:`~bm2cp.models.comm.dense.DenseCommunication`. The ego sends nothing and fuses all its own cells; an
agent without valid features sends nothing. Counted by the same :class:`~bm2cp.models.comm.message.Message`
sizes as every BEV message (values, indices, bytes, non-zero values).
"""

from __future__ import annotations

import torch

from bm2cp.models.comm.send import send_cells
from bm2cp.models.parts import AgentFeatures, CommOutput, Communication


class OccupiedCommunication(Communication):
    """Send the occupied cells; ``mask`` is 1 on every ego cell and on each valid collaborator's occupied cells."""

    needs_confidence = False
    reads_maps = False  # occupancy only

    def forward(
        self,
        features: AgentFeatures,
        *,
        record_len: torch.Tensor,
        to_ego: torch.Tensor,
        confidence: torch.Tensor | None = None,
    ) -> CommOutput:
        return send_cells(features, record_len=record_len, to_ego=to_ego, selection=features.occupancy > 0)
