import math

import numpy as np
import torch

from bm2cp.models.camera.frustum import frustum_points
from bm2cp.models.camera.lss import LiftSplatEncoder
from bm2cp.models.depth.cooperative import NearbyDepth, PredictedDepth
from bm2cp_testkit import LITE_GRID, camera_rig, make_batch


def _slow_lift_splat(prob, feats, intr, c2l, agent, num_agents, centers, stride, grid, z_range):
    """float64 loops over cameras, bins and pixels: per-cell sum divided by the distinct rays reaching the cell."""
    m, d, h, w = prob.shape
    c = feats.shape[1]
    x0, y0 = grid.pc_range[0], grid.pc_range[1]
    vx, vy = grid.voxel_size[0], grid.voxel_size[1]
    out = np.zeros((num_agents, c, grid.ny, grid.nx))
    rays = {}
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
                        rays.setdefault((int(agent[cam]), iy, ix), set()).add((cam, i, j))
    count = np.zeros((num_agents, 1, grid.ny, grid.nx))
    for (a, iy, ix), seen in rays.items():
        count[a, 0, iy, ix] = len(seen)
    return out / np.maximum(count, 1.0), count


def _slow_coverage(intr, c2l, height, width, d_min, d_max, grid, z_range, levels=401):
    """float64: cell centres at ``levels`` heights over z_range, projected; (M, ny, nx) bool (any height inside)."""
    x0, y0 = grid.pc_range[0], grid.pc_range[1]
    vx, vy = grid.voxel_size[0], grid.voxel_size[1]
    xs = x0 + (np.arange(grid.nx) + 0.5) * vx
    ys = y0 + (np.arange(grid.ny) + 0.5) * vy
    zs = np.linspace(z_range[0], z_range[1], levels)
    zz, yy, xx = np.meshgrid(zs, ys, xs, indexing="ij")
    pts = np.stack([xx, yy, zz], axis=-1)
    out = []
    for k, t in zip(intr.double().numpy(), c2l.double().numpy()):
        cam = (pts - t[:3, 3]) @ t[:3, :3]  # R^T (p - t)
        z = cam[..., 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            u = (cam @ k[0]) / z
            v = (cam @ k[1]) / z
        ok = (z >= d_min) & (z <= d_max) & (u >= -0.5) & (u <= width - 0.5) & (v >= -0.5) & (v <= height - 0.5)
        out.append(ok.any(axis=0))
    return np.stack(out)


def test_lift_splat_matches_slow_reference_on_a_tiny_frustum():
    torch.manual_seed(0)
    enc = LiftSplatEncoder(grid=LITE_GRID, out_channels=3, num_bins=5, d_min=2.0, d_max=40.0, widths=(8, 8))
    intr, c2l = camera_rig(2, 2, height=16, width=24, focal=12.0)
    intr, c2l = intr.reshape(-1, 3, 3)[:3], c2l.reshape(-1, 4, 4)[:3]
    c2l[2, :3, 3] = torch.tensor([3.0, -2.0, 0.5])
    agent = torch.tensor([0, 0, 1])
    prob = torch.softmax(torch.randn(3, 5, 4, 6), dim=1)
    feats = torch.randn(3, 3, 4, 6)
    bev, rays = enc._lift_splat(prob=prob, feats=feats, intrinsics=intr, cam_to_lidar=c2l, agent=agent,
                                num_agents=2, stride=4)
    ref, ref_rays = _slow_lift_splat(prob, feats, intr, c2l, agent, 2, enc.bins.centers, 4, LITE_GRID, enc.z_range)
    assert np.abs(ref).sum() > 1.0 and ref_rays.max() > 1  # the frustum lands in the grid, some cells see >1 ray
    np.testing.assert_allclose(rays.double().numpy(), ref_rays)
    np.testing.assert_allclose(bev.double().numpy(), ref, atol=1e-5)


def test_ray_mean_is_bounded_by_the_pixel_features_and_has_exact_gradients():
    torch.manual_seed(2)
    enc = LiftSplatEncoder(grid=LITE_GRID, out_channels=2, num_bins=4, d_min=2.0, d_max=30.0, widths=(8, 8))
    intr, c2l = camera_rig(1, 2, height=8, width=12, focal=8.0)
    intr, c2l = intr.reshape(-1, 3, 3), c2l.reshape(-1, 4, 4)
    agent = torch.tensor([0, 0])
    prob = torch.softmax(torch.randn(2, 4, 2, 3, dtype=torch.float64), dim=1).requires_grad_()
    feats = torch.randn(2, 2, 2, 3, dtype=torch.float64, requires_grad=True)

    def splat(p, f):
        return enc._lift_splat(prob=p, feats=f, intrinsics=intr, cam_to_lidar=c2l, agent=agent, num_agents=1,
                               stride=4)[0]

    # |ray mean| <= max over pixels of |feature| (each ray contributes p <= 1 times its pixel's feature).
    assert float(splat(prob, feats).detach().abs().max()) <= float(feats.detach().abs().max()) + 1e-12
    probe = torch.randn(3, 1, 2, *LITE_GRID.shape, dtype=torch.float64)  # 3 random read-outs keep gradcheck small
    assert torch.autograd.gradcheck(lambda p, f: (splat(p, f) * probe).sum(dim=(1, 2, 3, 4)), (prob, feats))


def test_frustum_coverage_matches_a_dense_float64_reference():
    from bm2cp.models.camera.frustum import frustum_coverage

    intr, c2l = camera_rig(1, 3, height=12, width=20, focal=10.0)
    intr, c2l = intr.reshape(-1, 3, 3), c2l.reshape(-1, 4, 4)
    c2l[1, :3, 3] = torch.tensor([2.0, 1.0, -0.5])
    c2l[2, :3, :3] = c2l[2, :3, :3] @ torch.tensor([[1.0, 0.0, 0.0], [0.0, 0.8, -0.6], [0.0, 0.6, 0.8]])  # pitched
    enc = LiftSplatEncoder(grid=LITE_GRID, out_channels=2, num_bins=4, d_min=2.0, d_max=30.0, widths=(8, 8))
    got = frustum_coverage(intrinsics=intr, cam_to_lidar=c2l, image_size=(12, 20), depth_range=(2.0, 30.0),
                           cell_centres=enc.cell_centres, z_range=enc.z_range).view(3, *LITE_GRID.shape)
    ref = _slow_coverage(intr, c2l, 12, 20, 2.0, 30.0, LITE_GRID, enc.z_range)
    assert ref.sum() > 100
    # A dense sampling can only miss a segment's sliver inside the frustum: allow a few boundary cells.
    assert np.all(ref <= got.numpy()) and int((got.numpy() & ~ref).sum()) <= 0.02 * ref.sum()
    # Cells behind the camera and beyond d_max are never covered.
    assert not bool(got[0, :, : LITE_GRID.nx // 2 - 1].any())


def test_camera_occupancy_is_the_frustum_not_the_depth_mass():
    torch.manual_seed(4)
    enc = LiftSplatEncoder(grid=LITE_GRID, out_channels=4, num_bins=6, widths=(8, 8, 8), depth_sources=PredictedDepth()).eval()
    batch = make_batch(record_len=(2,), num_cams=2, seed=5)
    other = make_batch(record_len=(2,), num_cams=2, seed=5)
    other.cameras.images.mul_(-3.0).add_(2.0)  # other images: another depth distribution, same geometry
    with torch.no_grad():
        a, b = enc(batch), enc(other)
    assert not torch.allclose(a.bev, b.bev)
    assert torch.equal(a.occupancy, b.occupancy)
    cams = batch.cameras
    ref = _slow_coverage(cams.intrinsics.reshape(-1, 3, 3), cams.cam_to_lidar.reshape(-1, 4, 4), 32, 48,
                         enc.bins.d_min, enc.bins.d_max, LITE_GRID, enc.z_range).reshape(2, 2, *LITE_GRID.shape)
    got, ref = a.occupancy[:, 0].bool().numpy(), ref.any(axis=1)
    # float32 cell centres vs float64: cells on a frustum face may flip either way.
    assert ref.sum() > 1000 and int((got != ref).sum()) <= 0.01 * ref.sum()
    # Covered cells include cells with (almost) no depth mass: a "mass > 0.01" rule would drop them.
    assert float((a.occupancy[:, 0] > 0).float().mean()) > float((a.bev.norm(dim=1) > 1e-2 * a.bev.norm(dim=1).max()).float().mean())


def test_frustum_z_range_is_the_grid_unless_overridden():
    enc = LiftSplatEncoder(grid=LITE_GRID, out_channels=2, num_bins=4, widths=(8, 8))
    assert enc.z_range == (LITE_GRID.pc_range[2], LITE_GRID.pc_range[5])
    assert LiftSplatEncoder(grid=LITE_GRID, out_channels=2, num_bins=4, widths=(8, 8), z_range=(-2.0, 0.5)).z_range \
        == (-2.0, 0.5)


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
    enc = LiftSplatEncoder(grid=LITE_GRID, out_channels=4, num_bins=6, widths=(8, 8, 8), depth_sources=NearbyDepth()).eval()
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
