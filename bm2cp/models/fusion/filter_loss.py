"""Supervision of BM2CP's camera-voxel filter (paper Eq. 5): a class-balanced BCE on the GT footprint.

Why (a deviation, recorded here and in :mod:`bm2cp.models.fusion.modal_filter`): the paper trains the filter
``A = [MHA(V^l, V^c, V^c) > 0.5]`` through the detection loss alone. Through the soft weight of training, the
detection loss reaches the filter only as ``dL/dv~_C . v_C`` on camera-only cells, which is small wherever the
lifted camera features are small or carry no box evidence; trained that way the filter's weights stay at their
initial value and it keeps every camera-only cell at test. The filter's job is to keep the camera-only cells
that hold an object and drop the depth smear around it, so its weight is supervised as that decision.

Target: 1 for a scored cell (:class:`~bm2cp.models.parts.CameraFilterResult` ``scored``) whose centre lies in
the BEV footprint of a GT box of its agent (the sample's GT moved into each agent's own frame,
:func:`~bm2cp.models.agent_gt.agent_frame_gt`), else 0. The loss is class-balanced: the mean BCE over the
positive cells and the mean BCE over the negative cells of the batch, each weighted one half (a term without
cells is 0). With balanced classes the minimiser is ``w > 0.5`` exactly where the features make an object more
likely than the base rate of object cells among camera-only ones, so the paper's 0.5 threshold keeps its form
as a likelihood-ratio test; a plain BCE would calibrate ``w`` to the (rare) posterior and keep almost nothing.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

from bm2cp.data.sample import Batch
from bm2cp.models.agent_gt import agent_frame_gt
from bm2cp.models.comm.importance import box_footprint
from bm2cp.models.parts import AuxiliaryLoss, CameraFilterResult, ModelOutput

#: Clamp of the weight before the log of the BCE (the weight is a sigmoid, so it can saturate in float32).
_EPS = 1.0e-6


def filter_targets(result: CameraFilterResult, batch: Batch) -> torch.Tensor:
    """(A, 1, ny, nx) float 0 / 1: scored cells on a GT footprint of their agent.

    The filter's rows are every agent of the batch (collaborative models) or each sample's ego only.
    """
    a = int(result.weight.shape[0])
    if a == int(batch.record_len.sum()):
        gt = agent_frame_gt(batch, result.grid)
    elif a == batch.batch_size:
        gt = list(batch.gt_boxes)
    else:
        raise ValueError(f"camera filter has {a} rows for {batch.batch_size} samples of "
                         f"{int(batch.record_len.sum())} agents")
    device = result.weight.device
    foot = torch.stack([box_footprint(g.to(device), result.grid) for g in gt]).unsqueeze(1)
    return (foot & result.scored).to(result.weight.dtype)


def balanced_filter_bce(result: CameraFilterResult, target: torch.Tensor) -> torch.Tensor:
    """Half the mean BCE over positive scored cells plus half that over negative ones (0 for an empty class)."""
    w = result.weight.clamp(_EPS, 1.0 - _EPS)
    total = w.sum() * 0.0  # keeps the graph when nothing is scored
    for cls in (1.0, 0.0):
        cells = result.scored & (target == cls)
        if bool(cells.any()):
            total = total + 0.5 * F.binary_cross_entropy(w[cells], target[cells])
    return total


class CameraFilterLoss(AuxiliaryLoss):
    """``{"camera_filter": weight * balanced BCE}`` from the model output's camera features (module doc).

    An output whose camera features carry no filter result (no camera encoder, a modal fusion that does not
    filter) gives no term.
    """

    def __init__(self, *, weight: float) -> None:
        super().__init__()
        if weight < 0:
            raise ValueError(f"camera filter loss weight {weight} must be >= 0")
        self.weight = float(weight)

    def forward(self, output: ModelOutput, batch: Batch) -> dict[str, torch.Tensor]:
        cam = output.camera
        result = None if cam is None else cam.camera_filter
        if result is None:
            return {}
        return {"camera_filter": self.weight * balanced_filter_bce(result, filter_targets(result, batch))}
