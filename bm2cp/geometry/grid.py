"""The BEV / voxel grid every part of a model shares: its range, cell size and cell indexing.

Convention: x <-> column ``ix``, y <-> row ``iy`` (maps are ``(C, ny, nx)``); cell ``(iy, ix)`` covers
``[x_min + ix vx, x_min + (ix + 1) vx) x [y_min + iy vy, y_min + (iy + 1) vy)`` and is centred at
``(x_min + (ix + .5) vx, y_min + (iy + .5) vy)``; a point's cell is ``floor((x - x_min) / vx)`` (and likewise
in y and z).

Cell counts are ``extent / voxel_size`` rounded to the nearest integer (at least 1): the quotient of two decimal
sizes is not exact in floating point (``76.8 / 0.4`` is ``191.99999999999997``), and truncating it would drop
the last row.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch


@dataclass(frozen=True)
class BEVGridSpec:
    """A regular voxel grid over a point-cloud range.

    Attributes:
        pc_range: ``(x_min, y_min, z_min, x_max, y_max, z_max)`` in metres, in the grid owner's LiDAR frame.
        voxel_size: ``(vx, vy, vz)`` metres; a pillar grid has ``vz = z_max - z_min`` (``nz = 1``).
    """

    pc_range: tuple[float, float, float, float, float, float]
    voxel_size: tuple[float, float, float]

    def __post_init__(self) -> None:
        if len(self.pc_range) != 6 or len(self.voxel_size) != 3:
            raise ValueError(f"pc_range needs 6 and voxel_size 3 values, got {self.pc_range}, {self.voxel_size}")
        object.__setattr__(self, "pc_range", tuple(float(v) for v in self.pc_range))
        object.__setattr__(self, "voxel_size", tuple(float(v) for v in self.voxel_size))
        for axis in range(3):
            extent = self.pc_range[axis + 3] - self.pc_range[axis]
            if extent <= 0 or self.voxel_size[axis] <= 0:
                raise ValueError(f"empty range or non-positive voxel size on axis {axis}: {self}")

    def _count(self, axis: int) -> int:
        n = (self.pc_range[axis + 3] - self.pc_range[axis]) / self.voxel_size[axis]
        return max(1, int(round(n)))

    @property
    def nx(self) -> int:
        return self._count(0)

    @property
    def ny(self) -> int:
        return self._count(1)

    @property
    def nz(self) -> int:
        return self._count(2)

    @property
    def shape(self) -> tuple[int, int]:
        """``(ny, nx)``, the spatial shape of a BEV map on this grid."""
        return (self.ny, self.nx)

    def downsample(self, stride: int) -> "BEVGridSpec":
        """The grid of a map downsampled ``stride`` times in x and y (same range, larger cells)."""
        if self.nx % stride or self.ny % stride:
            raise ValueError(f"grid {self.nx}x{self.ny} is not divisible by stride {stride}")
        vx, vy, vz = self.voxel_size
        return BEVGridSpec(pc_range=self.pc_range, voxel_size=(vx * stride, vy * stride, vz))

    def cell_centers(self, device: torch.device | str | None = None) -> torch.Tensor:
        """(ny, nx, 2) float32 ``(x, y)`` centre of every cell."""
        x0, y0 = self.pc_range[0], self.pc_range[1]
        vx, vy = self.voxel_size[0], self.voxel_size[1]
        xs = x0 + (torch.arange(self.nx, device=device, dtype=torch.float32) + 0.5) * vx
        ys = y0 + (torch.arange(self.ny, device=device, dtype=torch.float32) + 0.5) * vy
        gy, gx = torch.meshgrid(ys, xs, indexing="ij")
        return torch.stack([gx, gy], dim=-1)
