"""Warp BEV feature maps between agents' frames with ``affine_grid`` / ``grid_sample``.

A map on grid G in frame ``src`` is resampled onto the same grid G in frame ``dst``: the output cell centred
at ``p_dst`` reads the input at ``p_src = T_src_to_dst^-1 p_dst`` (BEV: the x/y rows of the 4x4, i.e. yaw and
translation; roll/pitch/z are dropped). Grid orientation (interfaces.md): column ix <-> x, row iy <-> y,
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
