"""Warp BEV feature maps between agents' frames with ``affine_grid`` / ``grid_sample``.

A map on grid G in frame ``src`` is resampled onto the same grid G in frame ``dst``: the output cell centred
at ``p_dst`` reads the input at ``p_src = T_src_to_dst^-1 p_dst`` (BEV: the x/y rows of the 4x4, i.e. yaw and
translation; roll/pitch/z are dropped). Grid orientation (:mod:`bm2cp.geometry.grid`): column ix <-> x, row iy <-> y,
index 0 at the range minimum, which is exactly ``grid_sample``'s normalised -1 with ``align_corners=False``,
so no axis flip is needed. Cells that read outside the source map get zeros.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

from bm2cp.models.parts import BEVGridSpec


def bev_affine_theta(transforms: torch.Tensor, grid: BEVGridSpec) -> torch.Tensor:
    """(A, 4, 4) src -> dst transforms -> (A, 2, 3) ``affine_grid`` matrices in normalised coordinates."""
    t = transforms.to(torch.float64)
    inv = torch.linalg.inv(t)
    m = torch.zeros((t.shape[0], 3, 3), dtype=torch.float64, device=t.device)
    m[:, :2, :2] = inv[:, :2, :2]
    m[:, :2, 2] = inv[:, :2, 3]
    m[:, 2, 2] = 1.0
    x0, y0, _, x1, y1, _ = grid.pc_range
    norm = torch.tensor(
        [[2.0 / (x1 - x0), 0.0, -(x0 + x1) / (x1 - x0)], [0.0, 2.0 / (y1 - y0), -(y0 + y1) / (y1 - y0)], [0, 0, 1.0]],
        dtype=torch.float64,
        device=t.device,
    )
    theta = norm @ m @ torch.linalg.inv(norm)
    return theta[:, :2, :]


def warp_bev(
    features: torch.Tensor, transforms: torch.Tensor, grid: BEVGridSpec, *, mode: str = "bilinear"
) -> torch.Tensor:
    """Resample (A, C, ny, nx) maps, each in its own frame, into their destination frames.

    Args:
        features: (A, C, ny, nx) maps on ``grid``.
        transforms: (A, 4, 4) source -> destination transform of each map.
        grid: the grid of the maps (the same grid in both frames).
        mode: ``"bilinear"`` for features, ``"nearest"`` for masks.

    Returns:
        (A, C, ny, nx) maps in the destination frames (differentiable in ``features``).
    """
    if features.shape[0] == 0:
        return features
    theta = bev_affine_theta(transforms, grid).to(features.dtype)
    sampling = F.affine_grid(theta, list(features.shape), align_corners=False)
    return F.grid_sample(features, sampling, mode=mode, padding_mode="zeros", align_corners=False)


def bilinear_taps(
    transforms: torch.Tensor, grid: BEVGridSpec, *, dtype: torch.dtype = torch.float32
) -> tuple[torch.Tensor, torch.Tensor]:
    """The four source cells and weights of every output cell of a bilinear :func:`warp_bev`.

    Same sampling as ``grid_sample`` (bilinear, zero padding, ``align_corners=False``; the unnormalisation and
    corner weights of PyTorch's CPU kernel): taps in the order north-west, north-east, south-west, south-east;
    a tap outside the source map has weight 0 (its index is clamped into the map).

    Args:
        transforms: (A, 4, 4) source -> destination transform of each map.
        grid: the grid of the maps (ny, nx cells).
        dtype: dtype of the sampling computation and of the weights (that of the maps).

    Returns:
        index (A * ny * nx, 4) int64 rows of the flat (A * ny * nx) source cells (map-major, then ``iy * nx + ix``)
        and weight (A * ny * nx, 4), one row per output cell in the same order.
    """
    a = transforms.shape[0]
    ny, nx = grid.shape
    theta = bev_affine_theta(transforms, grid).to(dtype)
    sampling = F.affine_grid(theta, [a, 1, ny, nx], align_corners=False)  # (A, ny, nx, 2) normalised (x, y)
    x = (sampling[..., 0] + 1) * (nx / 2) - 0.5
    y = (sampling[..., 1] + 1) * (ny / 2) - 0.5
    x0, y0 = x.floor(), y.floor()
    east, north = x - x0, y - y0
    west, south = 1 - east, 1 - north
    weight = torch.stack([south * west, south * east, north * west, north * east], dim=-1)
    xs = torch.stack([x0, x0 + 1, x0, x0 + 1], dim=-1)
    ys = torch.stack([y0, y0, y0 + 1, y0 + 1], dim=-1)
    inside = (xs >= 0) & (xs < nx) & (ys >= 0) & (ys < ny)
    index = ys.clamp(0, ny - 1).long() * nx + xs.clamp(0, nx - 1).long()
    index = index + torch.arange(a, device=index.device).view(a, 1, 1, 1) * (ny * nx)
    weight = torch.where(inside, weight, torch.zeros_like(weight))
    return index.reshape(-1, 4), weight.reshape(-1, 4)


def warp_cells(cells: torch.Tensor, transforms: torch.Tensor, grid: BEVGridSpec) -> torch.Tensor:
    """Bilinear :func:`warp_bev` of channels-last maps: (A * ny * nx, C) cells -> (A, ny, nx, C).

    The weighted sum of each output cell's four taps is one ``embedding_bag`` over whole C-channel rows, which
    on CPU is several times faster than ``grid_sample`` on (A, C, ny, nx) planes (forward and backward); the
    values are those of :func:`warp_bev` up to float rounding.
    """
    a = transforms.shape[0]
    ny, nx = grid.shape
    if a == 0:
        return cells.new_zeros((0, ny, nx, cells.shape[1]))
    index, weight = bilinear_taps(transforms, grid, dtype=cells.dtype)
    out = F.embedding_bag(index, cells, per_sample_weights=weight, mode="sum")
    return out.view(a, ny, nx, cells.shape[1])
