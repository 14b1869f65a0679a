import math

import numpy as np
import torch

from bm2cp.models.camera.frustum import frustum_points
from bm2cp.models.camera.lss import LiftSplatEncoder
from bm2cp_testkit import LITE_GRID, camera_rig, make_batch


def _slow_lift_splat(prob, feats, intr, c2l, agent, num_agents, centers, stride, grid, z_range):
    """float64 loops over cameras, bins and pixels."""
    m, d, h, w = prob.shape
    c = feats.shape[1]
    x0, y0 = grid.pc_range[0], grid.pc_range[1]
    vx, vy = grid.voxel_size[0], grid.voxel_size[1]
    out = np.zeros((num_agents, c, grid.ny, grid.nx))
    mass = np.zeros((num_agents, 1, grid.ny, grid.nx))
    for cam in range(m):
        kinv = np.linalg.inv(intr[cam].double().numpy())
        t = c2l[cam].double().numpy()
        for b in range(d):
            for i in range(h):
                for j in range(w):
                    u, v = stride * j + (stride - 1) / 2, stride * i + (stride - 1) / 2
                    p = kinv @ np.array([u, v, 1.0]) * float(centers[b])
                    x, y, z = t[:3, :3] @ p + t[:3, 3]
                    ix, iy = math.floor((x - x0) / vx), math.floor((y - y0) / vy)
                    if 0 <= ix < grid.nx and 0 <= iy < grid.ny and z_range[0] <= z < z_range[1]:
                        out[int(agent[cam]), :, iy, ix] += float(prob[cam, b, i, j]) * feats[cam, :, i, j].double().numpy()
                        mass[int(agent[cam]), 0, iy, ix] += float(prob[cam, b, i, j])
    return out, mass


def test_lift_splat_matches_slow_reference_on_a_tiny_frustum():
    torch.manual_seed(0)
    enc = LiftSplatEncoder(grid=LITE_GRID, out_channels=3, num_bins=5, d_min=2.0, d_max=40.0, widths=(8, 8))
    intr, c2l = camera_rig(2, 2, height=16, width=24, focal=12.0)
    intr, c2l = intr.reshape(-1, 3, 3)[:3], c2l.reshape(-1, 4, 4)[:3]
    c2l[2, :3, 3] = torch.tensor([3.0, -2.0, 0.5])
    agent = torch.tensor([0, 0, 1])
    prob = torch.softmax(torch.randn(3, 5, 4, 6), dim=1)
    feats = torch.randn(3, 3, 4, 6)
    bev, mass = enc._lift_splat(prob=prob, feats=feats, intrinsics=intr, cam_to_lidar=c2l, agent=agent,
                                num_agents=2, stride=4)
    ref, ref_mass = _slow_lift_splat(prob, feats, intr, c2l, agent, 2, enc.bins.centers, 4, LITE_GRID, enc.z_range)
    assert np.abs(ref).sum() > 1.0  # the frustum does land in the grid
    np.testing.assert_allclose(bev.double().numpy(), ref, atol=1e-4)
    np.testing.assert_allclose(mass.double().numpy(), ref_mass, atol=1e-5)


def test_frustum_uses_resized_intrinsics_over_the_whole_field_of_view():
    intr, c2l = camera_rig(1, 1, height=16, width=32, focal=16.0)
    pts = frustum_points(intrinsics=intr[0], cam_to_lidar=c2l[0], depths=torch.tensor([10.0]), h=2, w=4, stride=8)
    # Feature column 0 covers image columns 0..7 (centre 3.5), column 3 covers 24..31 (centre 27.5).
    az = torch.atan2(pts[0, 0, 0, :, 1], pts[0, 0, 0, :, 0])
    expect = torch.atan(-(torch.tensor([3.5, 11.5, 19.5, 27.5]) - 15.5) / 16.0)
    assert torch.allclose(az, expect, atol=1e-5)
    assert torch.allclose(pts[0, 0, ..., 0], torch.full((2, 4), 10.0), atol=1e-5)  # depth along the optical axis


def test_invalid_cameras_contribute_nothing():
    torch.manual_seed(1)
    enc = LiftSplatEncoder(grid=LITE_GRID, out_channels=4, num_bins=6, widths=(8, 8, 8), depth_mode="all").eval()
    batch = make_batch(record_len=(2,), num_cams=2, seed=3)
    batch.cameras.valid[1, 1] = False
    batch.cameras.images[1, 1] = 1e3  # garbage that must not leak
    one_cam = make_batch(record_len=(2,), num_cams=2, seed=3)
    one_cam.cameras.valid[1, 1] = False
    one_cam.cameras.images[1, 1] = -7.0
    with torch.no_grad():
        a, b = enc(batch), enc(one_cam)
    assert torch.allclose(a.bev, b.bev) and torch.equal(a.occupancy, b.occupancy)
    assert torch.all(a.depth_source[1, 1] == 0)
    h, w = a.depth_logits.shape[-2:]
    to_agent1 = [m for m in a.messages[0] if m.receiver == 1]
    assert to_agent1 and all(bool(torch.all(m.indices // (h * w) == 0)) for m in to_agent1)  # nothing for camera 1
    # No agent without any valid camera is marked valid; a batch with no camera gives zero maps.
    batch.cameras.valid[1] = False
    with torch.no_grad():
        c = enc(batch)
    assert c.valid.tolist() == [True, False] and float(c.bev[1].abs().sum()) == 0.0
    assert float(c.occupancy[1].sum()) == 0.0
