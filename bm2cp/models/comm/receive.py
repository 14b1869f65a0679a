"""The receiving side of BEV communication: messages -> dense maps in the ego frame, with a data mask.

Each collaborator's message is scattered back to its own grid (zeros on unsent cells), then warped into the
ego frame with the transform sent along (the shared pose); its sent-cell mask is warped with nearest
sampling. The ego's own map is used as is, with a mask of ones. An agent that sent nothing gets zeros.
The sparse messages are scattered into one channels-last table of cells and warped by :func:`warp_cells` (the
bilinear ``grid_sample`` of :func:`warp_bev` as one gather of C-channel rows).
"""

from __future__ import annotations

import torch

from bm2cp.models.fusion.warp import warp_bev, warp_cells
from bm2cp.models.parts import AgentFeatures, CommOutput, sample_offsets


def receive_bev(
    features: AgentFeatures, comm: CommOutput, record_len: torch.Tensor
) -> tuple[torch.Tensor, torch.Tensor]:
    """Assemble what each ego fuses.

    Args:
        features: per-agent maps (own frames); only the ego rows are read directly.
        comm: the messages (bev kind) each sample's collaborators sent.
        record_len: (B,) agents per sample.

    Returns:
        maps (A_tot, C, ny, nx) in each sample's ego frame and mask (A_tot, 1, ny, nx) of received data.
    """
    bev = features.bev
    a, c, ny, nx = bev.shape
    offsets = sample_offsets(record_len)
    rows, values, cells, sent, transforms = [], [], [], [], []
    for start, msgs in zip(offsets, comm.messages):
        for m in msgs:
            if m.kind != "bev":
                continue
            base = len(rows) * ny * nx  # this message's rows in the cell table
            rows.append(start + m.sender)
            if m.indices is None:  # dense (C, ny, nx) message
                values.append(m.values.reshape(c, ny * nx).t())
                cells.append(torch.arange(ny * nx, device=bev.device) + base)
            else:
                values.append(m.values)
                cells.append(m.indices + base)
            sent.append(m.sent_mask())
            transforms.append(m.transform)
    ego_idx = torch.tensor(offsets, dtype=torch.long, device=bev.device)
    maps = bev.new_zeros((a, c, ny, nx)).index_copy(0, ego_idx, bev.index_select(0, ego_idx))
    mask = bev.new_zeros((a, 1, ny, nx))
    mask[ego_idx] = 1.0
    if rows:
        idx = torch.tensor(rows, dtype=torch.long, device=bev.device)
        t = torch.stack(transforms)
        table = bev.new_zeros((len(rows) * ny * nx, c)).index_copy(0, torch.cat(cells), torch.cat(values))
        warped = warp_cells(table, t, features.grid).permute(0, 3, 1, 2)  # (R, C, ny, nx)
        wmask = warp_bev(torch.stack(sent), t, features.grid, mode="nearest")
        maps = maps.index_copy(0, idx, warped)
        mask = mask.index_copy(0, idx, wmask)
    return maps, mask
