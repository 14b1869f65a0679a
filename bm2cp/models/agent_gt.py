"""Each agent's GT in its own LiDAR frame: what single-agent supervision (late fusion, BM2CP's importance map)
trains on.

The sample's GT (ego frame) is moved into every collaborator's frame with the *clean* pose
(``samples[b].to_ego_clean``; the shared ``to_ego`` when the batch carries no samples), and the boxes whose
centre lies in the grid are kept. Objects outside the ego's GT range are therefore never positives; they lie
outside the ego's grid too, where nothing the ego fuses lands.
"""

from __future__ import annotations

import torch

from bm2cp.data.sample import Batch
from bm2cp.models.comm.exchange import transform_boxes_torch
from bm2cp.models.parts import BEVGridSpec, sample_offsets


def agent_frame_gt(batch: Batch, grid: BEVGridSpec) -> list[torch.Tensor]:
    """A_tot tensors (M_a, 7): GT of every agent of the batch in its own frame, centres inside ``grid``."""
    x0, y0, _, x1, y1, _ = grid.pc_range
    out = []
    for bi, (start, n) in enumerate(zip(sample_offsets(batch.record_len), batch.record_len.tolist())):
        gt = batch.gt_boxes[bi]
        for j in range(int(n)):
            if j == 0:
                out.append(gt)
                continue
            if bi < len(batch.samples):
                t = torch.as_tensor(batch.samples[bi].to_ego_clean[j], dtype=torch.float32, device=gt.device)
            else:
                t = batch.to_ego[start + j].float().to(gt.device)
            g = transform_boxes_torch(gt.float(), torch.linalg.inv(t))
            keep = (g[:, 0] >= x0) & (g[:, 0] < x1) & (g[:, 1] >= y0) & (g[:, 1] < y1)
            out.append(g[keep])
    return out
