"""Pillar / voxel grouping against a sequential float64 reference."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from bm2cp.data.voxelize import voxelize
from bm2cp.models.parts import BEVGridSpec

GRID = BEVGridSpec(pc_range=(-4.0, -2.0, -3.0, 4.0, 2.0, 1.0), voxel_size=(1.0, 1.0, 4.0))
GRID3D = BEVGridSpec(pc_range=(-4.0, -2.0, -3.0, 4.0, 2.0, 1.0), voxel_size=(1.0, 1.0, 2.0))


def reference(clouds, grid, max_points, max_voxels):
    """Sequential 'first' grouping: {(cloud, iz, iy, ix): [points]} in first-appearance order."""
    lo, vs = np.array(grid.pc_range[:3]), np.array(grid.voxel_size)
    hi = np.array(grid.pc_range[3:])
    out = {}
    for ci, cloud in enumerate(clouds):
        if cloud is None:
            continue
        count = 0
        for p in cloud.numpy().astype(np.float64):
            if not ((p[:3] >= lo) & (p[:3] < hi)).all():
                continue
            ix, iy, iz = (math.floor(v) for v in (p[:3] - lo) / vs)
            key = (ci, iz, iy, ix)
            if key not in out:
                if count >= max_voxels:
                    continue
                count += 1
                out[key] = []
            if len(out[key]) < max_points:
                out[key].append(p)
    return out


def random_clouds(seed: int) -> list:
    g = torch.Generator().manual_seed(seed)
    def cloud(n):
        # Coarse coordinates put many points in the same voxels and on voxel borders, some out of range.
        xyz = torch.randint(-10, 11, (n, 3), generator=g).float() * torch.tensor([0.5, 0.25, 0.5])
        return torch.cat([xyz, torch.rand(n, 1, generator=g)], 1)
    return [cloud(60), None, torch.zeros((0, 4)), cloud(45)]


@pytest.mark.parametrize("grid", [GRID, GRID3D])
@pytest.mark.parametrize("max_points,max_voxels", [(32, 1000), (3, 1000), (2, 5)])
def test_first_mode_matches_sequential_reference(grid, max_points, max_voxels):
    clouds = random_clouds(1)
    vox = voxelize(clouds, grid=grid, max_points=max_points, max_voxels=max_voxels, mode="first")
    ref = reference(clouds, grid, max_points, max_voxels)
    assert [tuple(c) for c in vox.coords.tolist()] == list(ref)  # same voxels in the same order
    for v, pts in enumerate(ref.values()):
        n = int(vox.num_points[v])
        assert n == len(pts)
        np.testing.assert_allclose(vox.features[v, :n].numpy(), np.stack(pts), atol=1e-6)
        assert (vox.features[v, n:] == 0).all()


def test_random_mode_keeps_valid_subsets():
    clouds = random_clouds(2)
    g = torch.Generator().manual_seed(0)
    vox = voxelize(clouds, grid=GRID, max_points=2, max_voxels=4, mode="random", generator=g)
    ref = reference(clouds, GRID, max_points=10**6, max_voxels=10**6)
    per_cloud = torch.bincount(vox.coords[:, 0], minlength=4)
    assert per_cloud.tolist() == [4, 0, 0, 4]
    for v, key in enumerate(map(tuple, vox.coords.tolist())):
        allpts = np.stack(ref[key])
        n = int(vox.num_points[v])
        assert n == min(2, len(allpts))
        for p in vox.features[v, :n].numpy():  # every kept point is a point of that voxel
            assert np.isclose(allpts, p, atol=1e-6).all(axis=1).any()


def test_no_points_anywhere():
    vox = voxelize([None, torch.zeros((0, 4))], grid=GRID, max_points=4, max_voxels=10)
    assert vox.num_voxels == 0 and vox.features.shape == (0, 4, 4) and vox.coords.shape == (0, 4)


def test_upper_bound_excluded_and_lower_included():
    pts = torch.tensor([[4.0, 0.0, 0.0, 1.0], [-4.0, -2.0, -3.0, 1.0], [3.9999, 1.9999, 0.9999, 1.0]])
    vox = voxelize([pts], grid=GRID, max_points=4, max_voxels=10)
    assert vox.coords.tolist() == [[0, 0, 0, 0], [0, 0, 3, 7]]
