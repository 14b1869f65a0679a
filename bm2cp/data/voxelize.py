"""Voxel (pillar) grouping of point clouds in vectorised torch, on the points' device.

Points outside ``grid.pc_range`` (``min <= p < max`` per axis) are dropped. Each remaining point falls into one
voxel ``(iz, iy, ix)``; a pillar grid has ``nz = 1``. Grouping is sort based: one stable sort of int32 voxel
keys (out-of-range points get a key past every voxel, so they sort last and need no compaction pass), the
segment starts of the sorted keys for the voxels, and a rank of each point inside its voxel.

Selection when a cap is hit (the field's spconv voxel generator behaves like ``"first"``):
- ``mode="first"``: a voxel keeps its first ``max_points`` points in cloud order; an agent keeps its first
  ``max_voxels`` voxels in order of first appearance (deterministic, equal to the sequential reference and to
  spconv 2.x's CPU ``PointToVoxel``).
- ``mode="random"``: a voxel keeps a uniformly random subset of ``max_points`` of its points and an agent a
  uniformly random subset of ``max_voxels`` voxels (an augmentation for training; draws from ``generator``
  or torch's default generator: one ``randperm`` of the in-range points, one ``rand`` per voxel).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, Sequence

import torch

from bm2cp.geometry.grid import BEVGridSpec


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


def _cell_keys(pts: torch.Tensor, grid: BEVGridSpec) -> torch.Tensor:
    """(N,) int32 cell ``(iz * ny + iy) * nx + ix`` of each point, ``nx * ny * nz`` (past every cell) for points
    outside the range (``lo <= p < hi`` per axis; NaN is outside)."""
    device = pts.device
    key = torch.zeros(pts.shape[0], dtype=torch.int32, device=device)
    inside = torch.ones(pts.shape[0], dtype=torch.bool, device=device)
    stride = 1
    for axis, n in enumerate((grid.nx, grid.ny, grid.nz)):
        # One column at a time: elementwise ops on (N,) views run far faster than broadcasts over (N, 3).
        p = pts[:, axis]
        lo, hi = grid.pc_range[axis], grid.pc_range[axis + 3]
        inside &= p >= lo
        inside &= p < hi
        # float32 arithmetic as the points'; the clamp guards the rounding of points a hair below the upper bound.
        cell = ((p - lo) / grid.voxel_size[axis]).floor_().to(torch.int32).clamp_(0, n - 1)
        key += cell * stride if stride > 1 else cell
        stride *= n
    # key + (stride - key) * outside: the same as masked_fill_(outside, stride), about 3x faster on the CPU
    # (torch 2.13, 80k int32 keys, measured).
    return key.add_((stride - key) * ~inside)


def _stable_sort(key: torch.Tensor, bound: int) -> tuple[torch.Tensor, torch.Tensor]:
    """Stable sort of (N,) int32 keys in [0, bound]: (sorted int32 keys, (N,) int64 source positions).
    Keys that fit int16 sort about 2.5x faster (torch 2.13 CPU, 120k keys, measured)."""
    if bound < 2**15:
        values, order = torch.sort(key.to(torch.int16), stable=True)
        return values.to(torch.int32), order
    return torch.sort(key, stable=True)


def _sort_first(cell: torch.Tensor, sizes: list[int], clouds: list[int], cells: int) -> tuple[torch.Tensor, torch.Tensor]:
    """In-range points sorted by (cloud, cell), cloud order within a cell: (K,) int32 keys
    ``cloud * cells + cell`` and (K,) int64 point indices. Cloud by cloud when a cloud's cells fit int16."""
    if cells >= 2**15:
        offset = torch.tensor([c * cells for c in clouds], device=cell.device, dtype=torch.int32)
        key = cell + torch.repeat_interleave(offset, torch.tensor(sizes, device=cell.device), output_size=cell.shape[0])
        key.masked_fill_(cell == cells, (clouds[-1] + 1) * cells)
        skey, src = _stable_sort(key, (clouds[-1] + 1) * cells)
        n = int(torch.searchsorted(skey, (clouds[-1] + 1) * cells))  # out-of-range points sorted last
        return skey[:n], src[:n]
    keys, srcs, start = [], [], 0
    for size, c in zip(sizes, clouds):
        skey, src = _stable_sort(cell[start:start + size], cells)
        n = int(torch.searchsorted(skey, cells))  # out-of-range points sorted last
        keys.append(skey[:n] + c * cells)
        srcs.append(src[:n] + start)
        start += size
    return torch.cat(keys), torch.cat(srcs)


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
        return _empty(max_points, nfeat, device)
    pts = torch.cat([c for _, c in present], dim=0).float()
    sizes, ids = [c.shape[0] for _, c in present], [i for i, _ in present]
    cells = grid.nx * grid.ny * grid.nz
    if (ids[-1] + 2) * cells >= 2**31:
        raise ValueError(f"{ids[-1] + 1} clouds of {cells} voxels overflow the int32 voxel keys")
    cell = _cell_keys(pts, grid)

    if mode == "random":
        idx = torch.nonzero(cell < cells).reshape(-1)
        n = idx.shape[0]
        perm = _draw(lambda dev: torch.randperm(n, device=dev, generator=generator), device, generator)
        idx = idx.index_select(0, perm)
        offset = torch.tensor([c * cells for c in ids], device=device, dtype=torch.int32)
        key = cell + torch.repeat_interleave(offset, torch.tensor(sizes, device=device), output_size=pts.shape[0])
        skey, order = _stable_sort(key.index_select(0, idx), (ids[-1] + 1) * cells)
        src = idx.index_select(0, order)  # point index in sorted order; within a voxel in random order
    else:
        skey, src = _sort_first(cell, sizes, ids, cells)  # within a voxel in cloud order
        n = skey.shape[0]
    if n == 0:
        return _empty(max_points, nfeat, device)
    new_voxel = torch.ones(n, dtype=torch.bool, device=device)
    new_voxel[1:] = skey[1:] != skey[:-1]
    starts = torch.nonzero(new_voxel).reshape(-1)  # (U,) first sorted position of each voxel
    inverse = torch.cumsum(new_voxel, 0) - 1  # voxel of each sorted point
    counts = torch.diff(starts, append=starts.new_tensor([n]))
    rank = torch.arange(n, device=device) - starts.index_select(0, inverse)
    ukey = skey.index_select(0, starts).long()
    u = ukey.shape[0]

    # Voxel selection per cloud: by first appearance, or by a random priority. Points are concatenated cloud by
    # cloud, so a voxel's first point index orders by cloud first, then by first appearance within the cloud.
    ucloud = ukey // cells
    if mode == "random":
        prio = _draw(lambda dev: torch.rand(u, device=dev, generator=generator, dtype=torch.float64), device, generator)
        vorder = torch.argsort(ucloud.double() * 2.0 + prio)
    else:
        vorder = torch.argsort(src.index_select(0, starts))
    vcloud = ucloud.index_select(0, vorder)
    first_of_cloud = torch.searchsorted(vcloud, vcloud, right=False)
    keep_v = (torch.arange(u, device=device) - first_of_cloud) < max_voxels
    kept = vorder[keep_v]  # unique-voxel ids in output order
    v = kept.shape[0]
    new_id = torch.full((u,), -1, dtype=torch.long, device=device)
    new_id[kept] = torch.arange(v, device=device)

    vid = new_id.index_select(0, inverse)
    features = pts.new_zeros((v * max_points, pts.shape[1]))
    if v == u and int(counts.max()) <= max_points:  # no cap hit (the usual case): every sorted point is kept
        slot, rows = vid * max_points + rank, src
    else:
        take = torch.nonzero((vid >= 0) & (rank < max_points)).reshape(-1)
        slot = vid.index_select(0, take) * max_points + rank.index_select(0, take)
        rows = src.index_select(0, take)
    _rows(features).index_copy_(0, slot, _rows(pts).index_select(0, rows))
    num_points = counts.index_select(0, kept).clamp(max=max_points)
    k = ukey.index_select(0, kept)
    rem = k % cells
    coords = torch.stack([k // cells, rem // (grid.ny * grid.nx), (rem // grid.nx) % grid.ny, rem % grid.nx], 1)
    return Voxels(features=features.view(v, max_points, -1), num_points=num_points, coords=coords)


def _rows(t: torch.Tensor) -> torch.Tensor:
    """A contiguous (N, 4) float32 tensor as (N,) 16-byte scalars (bit-exact view) for row gathers and scatters,
    which run about 3x faster on 1-D tensors (torch 2.13 CPU, measured); other shapes as they are."""
    if t.dtype == torch.float32 and t.dim() == 2 and t.shape[1] == 4 and t.is_contiguous():
        return t.view(torch.complex128).view(-1)
    return t


def _empty(max_points: int, nfeat: int, device: torch.device) -> Voxels:
    return Voxels(
        features=torch.zeros((0, max_points, nfeat), device=device),
        num_points=torch.zeros(0, dtype=torch.long, device=device),
        coords=torch.zeros((0, 4), dtype=torch.long, device=device),
    )
