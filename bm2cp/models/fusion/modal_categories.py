"""Voxel categories of BM2CP's modal fusion and the preferred category of each BEV cell.

A voxel is *LiDAR* when only the LiDAR branch put information into it, *camera* when only the camera branch
did, *hybrid* when both did and *normal* when neither (its features are zeros). With the encoding of
:class:`bm2cp.models.parts.CellModality` this is ``2 * lidar + camera``, and the preference order
``hybrid > LiDAR > camera > normal`` of the preference map is the numeric order, so a cell's preferred voxel
is the maximum category over its Z column.

Our LiDAR branch is PointPillars (one Z layer, as in the authors' setting) and the camera BEV has one Z cell, so
voxels and cells coincide in the models; the functions accept any number of Z layers.
"""

from __future__ import annotations

import torch

from bm2cp.models.parts import CellModality


def voxel_categories(lidar_occupied: torch.Tensor, camera_occupied: torch.Tensor) -> torch.Tensor:
    """Category of every voxel from two boolean occupancies of the same shape (e.g. (A, Z, ny, nx)) -> int64."""
    if lidar_occupied.shape != camera_occupied.shape:
        raise ValueError(f"occupancy shapes differ: {tuple(lidar_occupied.shape)} vs {tuple(camera_occupied.shape)}")
    return 2 * lidar_occupied.long() + camera_occupied.long()


def preferred_category(categories: torch.Tensor, *, z_dim: int = 1) -> torch.Tensor:
    """Preferred voxel category of each cell: the maximum over the Z dimension (kept with size 1)."""
    return categories.amax(dim=z_dim, keepdim=True)

