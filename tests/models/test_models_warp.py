"""BEV warp into the ego frame by known transforms."""

from __future__ import annotations

import math

import torch

from bm2cp.geometry.poses import pose_from_xyz_yaw
from bm2cp.models.fusion.warp import warp_bev
from bm2cp.models.parts import BEVGridSpec

RECT = BEVGridSpec(pc_range=(-8.0, -4.0, -3.0, 8.0, 4.0, 1.0), voxel_size=(0.8, 0.8, 4.0))  # nx 20, ny 10
SQUARE = BEVGridSpec(pc_range=(-4.0, -4.0, -3.0, 4.0, 4.0, 1.0), voxel_size=(0.8, 0.8, 4.0))


def _cell(grid: BEVGridSpec, x: float, y: float) -> tuple[int, int]:
    return int((y - grid.pc_range[1]) // grid.voxel_size[1]), int((x - grid.pc_range[0]) // grid.voxel_size[0])


def _t(x, y, yaw):
    return torch.tensor(pose_from_xyz_yaw(x, y, 0.0, yaw), dtype=torch.float32)[None]


def test_translation_moves_a_cell_by_whole_cells():
    f = torch.zeros(1, 1, RECT.ny, RECT.nx)
    iy, ix = _cell(RECT, 2.0, -1.0)  # agent-frame point (2.0, -1.0)
    f[0, 0, iy, ix] = 1.0
    out = warp_bev(f, _t(3 * 0.8, 2 * 0.8, 0.0), RECT)  # agent -> ego: +3 cells in x, +2 in y
    assert out[0, 0, iy + 2, ix + 3] > 0.999
    assert out.sum() < 1.001


def test_rotation_by_90_degrees():
    f = torch.zeros(1, 1, SQUARE.ny, SQUARE.nx)
    f[0, 0, *_cell(SQUARE, 2.0, 0.5)] = 1.0  # a point ahead of the agent, slightly left
    out = warp_bev(f, _t(0.0, 0.0, math.pi / 2), SQUARE)  # agent faces +y of the ego
    # (x, y) -> (-y, x): the cell centred at (2.0, 0.4) lands on (-0.4, 2.0)
    assert out[0, 0, *_cell(SQUARE, -0.4, 2.0)] > 0.999
    assert out.sum() < 1.001


def test_bilinear_warp_of_a_linear_field_matches_the_transform():
    """A linear field f(p) = a.x + b.y + c in the agent frame must read f(inv(T) p_ego) in the ego frame."""
    c = RECT.cell_centers()
    field = (0.3 * c[..., 0] - 0.7 * c[..., 1] + 2.0)[None, None]
    t = _t(1.1, -0.6, 0.35)
    out = warp_bev(field, t, RECT)[0, 0]
    inv = torch.linalg.inv(t[0].double())
    src = c.double() @ inv[:2, :2].T + inv[:2, 3]
    expect = 0.3 * src[..., 0] - 0.7 * src[..., 1] + 2.0
    # Keep cells whose source lies between cell centres (bilinear is exact there for a linear field).
    x0, y0, _, x1, y1, _ = RECT.pc_range
    interior = (src[..., 0] > x0 + 0.4) & (src[..., 0] < x1 - 0.4) & (src[..., 1] > y0 + 0.4) & (src[..., 1] < y1 - 0.4)
    assert interior.sum() > 80
    assert torch.allclose(out[interior].double(), expect[interior], atol=1e-4)
    outside = (src[..., 0] < x0 - 0.4) | (src[..., 0] > x1 + 0.4) | (src[..., 1] < y0 - 0.4) | (src[..., 1] > y1 + 0.4)
    assert (out[outside] == 0).all()


def test_identity_and_gradient():
    f = torch.randn(2, 3, RECT.ny, RECT.nx, requires_grad=True)
    out = warp_bev(f, torch.eye(4).expand(2, 4, 4), RECT)
    assert torch.allclose(out, f, atol=1e-5)
    out.sum().backward()
    assert f.grad is not None and f.grad.abs().sum() > 0
