"""BEVGridSpec: cell counts of the configured grids, cell centres, and the camera splat's indexing on it."""

from __future__ import annotations

import pytest
import torch

from bm2cp.geometry.grid import BEVGridSpec
from bm2cp.models import parts
from bm2cp.models.camera.splat import cell_index

LITE = BEVGridSpec(pc_range=(-51.2, -25.6, -3.0, 51.2, 25.6, 1.0), voxel_size=(0.8, 0.8, 4.0))


@pytest.mark.parametrize("pc_range, voxel, shape", [
    ((-51.2, -25.6, -3.0, 51.2, 25.6, 1.0), 0.8, (64, 128)),  # lite preset
    ((-140.8, -38.4, -3.0, 140.8, 38.4, 1.0), 0.4, (192, 704)),  # OPV2V full: 76.8 / 0.4 = 191.99999999999997
    ((-100.8, -40.0, -3.0, 100.8, 40.0, 1.0), 0.4, (200, 504)),  # DAIR full: 201.6 / 0.4 = 503.99999999999994
])
def test_counts_round_the_float_quotient_to_the_nearest_cell(pc_range, voxel, shape):
    grid = BEVGridSpec(pc_range=pc_range, voxel_size=(voxel, voxel, 4.0))
    assert grid.shape == shape and grid.nz == 1


def test_a_range_smaller_than_half_a_cell_still_has_one_cell():
    assert BEVGridSpec(pc_range=(0.0, 0.0, 0.0, 0.1, 1.0, 1.0), voxel_size=(1.0, 1.0, 1.0)).nx == 1


def test_models_parts_re_exports_the_one_grid_type():
    assert parts.BEVGridSpec is BEVGridSpec


def test_splat_puts_each_cell_centre_in_its_own_cell():
    centres = LITE.cell_centers().reshape(-1, 2)  # row-major (iy, ix)
    pts = torch.cat([centres, torch.zeros(centres.shape[0], 1)], dim=1)
    flat = cell_index(points=pts, group=torch.ones(pts.shape[0], dtype=torch.long), grid=LITE, z_range=(-3.0, 1.0))
    assert torch.equal(flat, torch.arange(LITE.ny * LITE.nx) + LITE.ny * LITE.nx)  # group 1 follows group 0
    outside = torch.tensor([[51.2, 0.0, 0.0], [-51.3, 0.0, 0.0], [0.0, 25.6, 0.0], [0.0, 0.0, 1.0]])
    assert (cell_index(points=outside, group=torch.zeros(4, dtype=torch.long), grid=LITE, z_range=(-3.0, 1.0))
            == -1).all()
