"""Anchors and the residual box coder of the PointPillars / SECOND anchor head.

Anchors: ``K`` per BEV cell (one per yaw in ``yaws``), centred on the cell centre at height ``z``, laid out
(ny, nx, K, 7) so that the head's (K, ny, nx) channel maps flatten to the same order after a permute.

Box coder (VoxelNet's residuals, Zhou & Tuzel, CVPR 2018, Sec. 2.2, kept by SECOND and PointPillars): with
``d = sqrt(l_a^2 + w_a^2)``, ``(dx/d, dy/d, dz/h_a, log(l/l_a), log(w/w_a), log(h/h_a), yaw - yaw_a)``.
"""

from __future__ import annotations

import math
from typing import Sequence

import torch

from bm2cp.models.parts import BEVGridSpec


def make_anchors(
    grid: BEVGridSpec,
    *,
    size: Sequence[float] = (3.9, 1.6, 1.56),
    z: float = -1.0,
    yaws: Sequence[float] = (0.0, math.pi / 2),
    device: torch.device | str | None = None,
) -> torch.Tensor:
    """(ny, nx, K, 7) float32 anchors ``(x, y, z, l, w, h, yaw)`` on the cell centres of ``grid``."""
    centers = grid.cell_centers(device)  # (ny, nx, 2)
    k = len(yaws)
    out = torch.empty((grid.ny, grid.nx, k, 7), dtype=torch.float32, device=device)
    out[..., 0:2] = centers[:, :, None, :]
    out[..., 2] = z
    out[..., 3:6] = torch.tensor(size, dtype=torch.float32, device=device)
    out[..., 6] = torch.tensor(yaws, dtype=torch.float32, device=device)
    return out


def encode_boxes(boxes: torch.Tensor, anchors: torch.Tensor) -> torch.Tensor:
    """(..., 7) boxes and matching (..., 7) anchors -> (..., 7) residual targets."""
    xa, ya, za, la, wa, ha, ra = anchors.unbind(-1)
    xg, yg, zg, lg, wg, hg, rg = boxes.unbind(-1)
    d = torch.sqrt(la * la + wa * wa)
    return torch.stack(
        [
            (xg - xa) / d,
            (yg - ya) / d,
            (zg - za) / ha,
            torch.log(lg.clamp(min=1e-5) / la),
            torch.log(wg.clamp(min=1e-5) / wa),
            torch.log(hg.clamp(min=1e-5) / ha),
            rg - ra,
        ],
        dim=-1,
    )


def decode_boxes(residuals: torch.Tensor, anchors: torch.Tensor) -> torch.Tensor:
    """Inverse of :func:`encode_boxes`: (..., 7) residuals + anchors -> (..., 7) boxes (yaw unwrapped)."""
    xa, ya, za, la, wa, ha, ra = anchors.unbind(-1)
    dx, dy, dz, dl, dw, dh, dr = residuals.unbind(-1)
    d = torch.sqrt(la * la + wa * wa)
    # Clamp the log sizes so an untrained head cannot overflow exp (e^4 ~ 55x the anchor).
    return torch.stack(
        [
            dx * d + xa,
            dy * d + ya,
            dz * ha + za,
            torch.exp(dl.clamp(max=4.0)) * la,
            torch.exp(dw.clamp(max=4.0)) * wa,
            torch.exp(dh.clamp(max=4.0)) * ha,
            dr + ra,
        ],
        dim=-1,
    )
