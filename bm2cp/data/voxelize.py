"""Voxel (pillar) grouping of point clouds in vectorised torch, on the points' device.

Points outside ``grid.pc_range`` (``min <= p < max`` per axis) are dropped. Each remaining point falls into one
voxel ``(iz, iy, ix)``; a pillar grid has ``nz = 1``. Grouping is sort based: one stable sort of the voxel
keys, ``unique_consecutive`` for the voxels, and a rank of each point inside its voxel.

Selection when a cap is hit (the field's spconv voxel generator behaves like ``"first"``):
- ``mode="first"``: a voxel keeps its first ``max_points`` points in cloud order; an agent keeps its first
  ``max_voxels`` voxels in order of first appearance (deterministic, equal to the sequential reference).
- ``mode="random"``: a voxel keeps a uniformly random subset of ``max_points`` of its points and an agent a
  uniformly random subset of ``max_voxels`` voxels (an augmentation for training; draws from ``generator``
  or torch's default generator).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, Sequence

import torch

from bm2cp.models.parts import BEVGridSpec


@dataclass
class Voxels:
    """Grouped points of several clouds.

    Attributes:
        features: (V, P, F) float32 points of each voxel (as given, e.g. ``x, y, z, intensity``), zero padded.
        num_points: (V,) int64 points kept in each voxel, 1 <= n <= P.
        coords: (V, 4) int64 ``(cloud index, iz, iy, ix)``; voxels sorted by cloud, then selection order.
    """

    features: torch.Tensor
    num_points: torch.Tensor
    coords: torch.Tensor

    @property
    def num_voxels(self) -> int:
        return int(self.num_points.shape[0])


def _draw(fn, device: torch.device, generator: torch.Generator | None) -> torch.Tensor:
    """Random draw on the generator's device (a CPU generator may serve CUDA points), moved to ``device``."""
    dev = device if generator is None else generator.device
    return fn(dev).to(device)


def voxelize(
    clouds: Sequence[torch.Tensor | None],
    *,
    grid: BEVGridSpec,
    max_points: int,
    max_voxels: int,
    mode: Literal["first", "random"] = "first",
    generator: torch.Generator | None = None,
) -> Voxels:
    """Group the points of several clouds into voxels of ``grid``.

    Args:
        clouds: point clouds (N_i, F >= 3) float, xyz first, each in the frame of ``grid``; ``None`` or empty
            clouds give no voxels. All on one device.
        grid: voxel grid (range and voxel size).
        max_points: P, points kept per voxel.
        max_voxels: voxels kept per cloud.
        mode: ``"first"`` or ``"random"`` selection when a cap is hit (module docstring).
        generator: random generator for ``mode="random"``.

    Returns:
        :class:`Voxels` with ``coords[:, 0]`` the index of the cloud in ``clouds``.
    """
    if mode not in ("first", "random"):
        raise ValueError(f"mode must be 'first' or 'random', got {mode!r}")
    if max_points < 1 or max_voxels < 1:
        raise ValueError(f"max_points and max_voxels must be positive, got {max_points}, {max_voxels}")
    present = [(i, c) for i, c in enumerate(clouds) if c is not None and c.shape[0] > 0]
    ref = next((c for c in clouds if c is not None), None)
    device = ref.device if ref is not None else torch.device("cpu")
    nfeat = ref.shape[1] if ref is not None else 4
    if not present:
        return Voxels(
            features=torch.zeros((0, max_points, nfeat), device=device),
            num_points=torch.zeros(0, dtype=torch.long, device=device),
            coords=torch.zeros((0, 4), dtype=torch.long, device=device),
        )
    pts = torch.cat([c for _, c in present], dim=0).float()
    cloud = torch.cat(
        [torch.full((c.shape[0],), i, dtype=torch.long, device=device) for i, c in present], dim=0
    )

    lo = torch.tensor(grid.pc_range[:3], device=device, dtype=torch.float32)
    hi = torch.tensor(grid.pc_range[3:], device=device, dtype=torch.float32)
    vs = torch.tensor(grid.voxel_size, device=device, dtype=torch.float32)
    dims = torch.tensor([grid.nx, grid.ny, grid.nz], device=device)
    xyz = pts[:, :3]
    inside = ((xyz >= lo) & (xyz < hi)).all(dim=1)
    pts, cloud, xyz = pts[inside], cloud[inside], xyz[inside]
    # Clamp guards the float rounding of points a hair below the upper bound.
    ijk = torch.minimum(((xyz - lo) / vs).floor().long(), dims - 1).clamp(min=0)  # (ix, iy, iz)
    cells = grid.nx * grid.ny * grid.nz
    key = cloud * cells + (ijk[:, 2] * grid.ny + ijk[:, 1]) * grid.nx + ijk[:, 0]

    n = key.shape[0]
    if mode == "random":
        perm = _draw(lambda dev: torch.randperm(n, device=dev, generator=generator), device, generator)
    else:
        perm = torch.arange(n, device=device)
    order = torch.argsort(key[perm], stable=True)
    src = perm[order]  # point index in sorted order; within a voxel in cloud (or random) order
    skey = key[src]
    ukey, inverse, counts = torch.unique_consecutive(skey, return_inverse=True, return_counts=True)
    starts = torch.cumsum(counts, 0) - counts
    rank = torch.arange(n, device=device) - starts[inverse]

    # Voxel selection per cloud: by first appearance (first point's cloud index), or by a random priority.
    ucloud = ukey // cells
    if mode == "random":
        u = ukey.shape[0]
        prio = _draw(lambda dev: torch.rand(u, device=dev, generator=generator, dtype=torch.float64), device, generator)
    else:
        prio = src[starts].double() / max(n, 1)
    vorder = torch.argsort(ucloud.double() * 2.0 + prio)
    vcloud = ucloud[vorder]
    first_of_cloud = torch.searchsorted(vcloud, vcloud, right=False)
    vrank = torch.arange(vorder.shape[0], device=device) - first_of_cloud
    keep_v = vrank < max_voxels
    kept = vorder[keep_v]  # unique-voxel ids in output order
    new_id = torch.full((ukey.shape[0],), -1, dtype=torch.long, device=device)
    new_id[kept] = torch.arange(kept.shape[0], device=device)

    vid = new_id[inverse]
    take = (vid >= 0) & (rank < max_points)
    features = pts.new_zeros((kept.shape[0], max_points, pts.shape[1]))
    features[vid[take], rank[take]] = pts[src[take]]
    num_points = torch.minimum(counts[kept], torch.tensor(max_points, device=device))
    k = ukey[kept]
    rem = k % cells
    coords = torch.stack([k // cells, rem // (grid.ny * grid.nx), (rem // grid.nx) % grid.ny, rem % grid.nx], 1)
    return Voxels(features=features, num_points=num_points, coords=coords)
