"""Splat: sum lifted frustum features into BEV cells (the Lift-Splat "cumsum trick", done as a scatter-add).

Every frustum point carries a feature vector (image feature x depth probability). Points that land in the same
BEV cell of the same agent are summed; the single Z cell spans ``[z_min, z_max)`` (the encoder's ``z_range``), so
collapsing Z is the sum itself (Philion & Fidler, "Lift, Splat, Shoot", ECCV 2020, Sec. 3.2). Cells and their
indexing are those of the model's :class:`~bm2cp.geometry.grid.BEVGridSpec` (only its x / y extent and cell
size are used).
"""

from __future__ import annotations

import torch

from bm2cp.geometry.grid import BEVGridSpec


def cell_index(
    *, points: torch.Tensor, group: torch.Tensor, grid: BEVGridSpec, z_range: tuple[float, float]
) -> torch.Tensor:
    """(P,) flat cell index ``(group * ny + iy) * nx + ix`` of each point, -1 outside the grid or ``z_range``."""
    nx, ny = grid.nx, grid.ny
    x_min, y_min = grid.pc_range[0], grid.pc_range[1]
    vx, vy = grid.voxel_size[0], grid.voxel_size[1]
    ix = torch.floor((points[:, 0] - x_min) / vx).long()
    iy = torch.floor((points[:, 1] - y_min) / vy).long()
    keep = (ix >= 0) & (ix < nx) & (iy >= 0) & (iy < ny) & (points[:, 2] >= z_range[0]) & (points[:, 2] < z_range[1])
    return torch.where(keep, (group * ny + iy) * nx + ix, torch.full_like(ix, -1))


def scatter_cells(*, flat: torch.Tensor, features: torch.Tensor, num_groups: int, grid: BEVGridSpec) -> torch.Tensor:
    """Sum (P, C) features into their (P,) valid flat cells -> (num_groups, C, ny, nx)."""
    nx, ny, c = grid.nx, grid.ny, features.shape[1]
    out = features.new_zeros(num_groups * ny * nx, c)
    # index_add_ is the vectorised scatter-sum (the cumsum trick's result without sorting).
    out.index_add_(0, flat, features)
    return out.view(num_groups, ny, nx, c).permute(0, 3, 1, 2).contiguous()
