"""Splat: sum lifted frustum features into BEV cells (the Lift-Splat "cumsum trick", done as a scatter-add).

Every frustum point carries a feature vector (image feature x depth probability). Points that land in the same
BEV cell of the same agent are summed; the single Z cell spans ``[z_min, z_max)`` (the encoder's ``z_range``), so
collapsing Z is the sum itself. Grid convention (interfaces.md): cell
``(iy, ix)`` has centre ``(x_min + (ix + 0.5) vx, y_min + (iy + 0.5) vy)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch


@dataclass(frozen=True)
class BEVGrid:
    """A BEV grid: x range ``[x_min, x_max)``, y range ``[y_min, y_max)``, cell sizes ``vx, vy`` (metres)."""

    x_min: float
    y_min: float
    x_max: float
    y_max: float
    vx: float
    vy: float

    @property
    def nx(self) -> int:
        return int(round((self.x_max - self.x_min) / self.vx))

    @property
    def ny(self) -> int:
        return int(round((self.y_max - self.y_min) / self.vy))

    @classmethod
    def from_range(cls, pc_range: tuple[float, ...] | list[float], vx: float, vy: float) -> "BEVGrid":
        """From a 6-value ``[x_min, y_min, z_min, x_max, y_max, z_max]`` range."""
        return cls(float(pc_range[0]), float(pc_range[1]), float(pc_range[3]), float(pc_range[4]), vx, vy)


def cell_index(*, points: torch.Tensor, group: torch.Tensor, grid: BEVGrid, z_range: tuple[float, float]) -> torch.Tensor:
    """(P,) flat cell index ``(group * ny + iy) * nx + ix`` of each point, -1 outside the grid or ``z_range``."""
    nx, ny = grid.nx, grid.ny
    ix = torch.floor((points[:, 0] - grid.x_min) / grid.vx).long()
    iy = torch.floor((points[:, 1] - grid.y_min) / grid.vy).long()
    keep = (ix >= 0) & (ix < nx) & (iy >= 0) & (iy < ny) & (points[:, 2] >= z_range[0]) & (points[:, 2] < z_range[1])
    return torch.where(keep, (group * ny + iy) * nx + ix, torch.full_like(ix, -1))


def scatter_cells(*, flat: torch.Tensor, features: torch.Tensor, num_groups: int, grid: BEVGrid) -> torch.Tensor:
    """Sum (P, C) features into their (P,) valid flat cells -> (num_groups, C, ny, nx)."""
    nx, ny, c = grid.nx, grid.ny, features.shape[1]
    out = features.new_zeros(num_groups * ny * nx, c)
    # index_add_ is the vectorised scatter-sum (the cumsum trick's result without sorting).
    out.index_add_(0, flat, features)
    return out.view(num_groups, ny, nx, c).permute(0, 3, 1, 2).contiguous()
