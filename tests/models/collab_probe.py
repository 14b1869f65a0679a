"""Probes of a collaborative fusion inside a whole detector (used by the V2VNet and CoBEVT tests).

``fused_change`` perturbs one collaborator's backbone map (its own frame) at one cell and returns how the fused
ego map (the collaborative fusion's output) changes: a model that uses the collaborator, with the warp into
the ego frame right, changes around the ego cell the perturbed cell maps to. The collaborator sits at a 90
degree yaw and a whole-cell shift from the ego, so its cell centres land on ego cell centres (the warp is exact).
"""

from __future__ import annotations

import math

import torch

from bm2cp.data.sample import Batch
from bm2cp.geometry.poses import pose_from_xyz_yaw
from bm2cp.models.parts import BEVGridSpec

#: Collaborator pose in the ego frame: 90 degrees yaw, shifted by (5, 2) cells of 0.8 m.
YAW, SHIFT = math.pi / 2, (4.0, 1.6)


def collaborator_pose() -> torch.Tensor:
    """(4, 4) collaborator -> ego transform."""
    return torch.tensor(pose_from_xyz_yaw(SHIFT[0], SHIFT[1], 0.0, YAW), dtype=torch.float32)


def cell_of(grid: BEVGridSpec, x: float, y: float) -> tuple[int, int]:
    """(iy, ix) of the cell holding (x, y); None-safe callers check the range."""
    return int((y - grid.pc_range[1]) // grid.voxel_size[1]), int((x - grid.pc_range[0]) // grid.voxel_size[0])


def ego_cell_of_collaborator_cell(grid: BEVGridSpec, iy: int, ix: int) -> tuple[int, int]:
    """Ego cell of the collaborator's cell (iy, ix) under :func:`collaborator_pose`."""
    x = grid.pc_range[0] + (ix + 0.5) * grid.voxel_size[0]
    y = grid.pc_range[1] + (iy + 0.5) * grid.voxel_size[1]
    c, s = math.cos(YAW), math.sin(YAW)
    return cell_of(grid, c * x - s * y + SHIFT[0], s * x + c * y + SHIFT[1])


def fused_change(model, batch: Batch, *, row: int, cell: tuple[int, int], value: float = 5.0) -> torch.Tensor:
    """(B, ny, nx) sum over channels of |fused map with agent ``row``'s backbone map raised by ``value`` at
    ``cell`` (its own frame) - fused map without|."""
    fused: list[torch.Tensor] = []
    hook_f = model.fusion.register_forward_hook(lambda mod, args, out: fused.append(out))

    def bump(mod, args, out):
        out.bev = out.bev.clone()
        out.bev[row, :, cell[0], cell[1]] += value
        return out

    model.eval()
    with torch.no_grad():
        model(batch)
        hook_b = model.backbone.register_forward_hook(bump)
        try:
            model(batch)
        finally:
            hook_b.remove()
    hook_f.remove()
    return (fused[1] - fused[0]).abs().sum(dim=1)
