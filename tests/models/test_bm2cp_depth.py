import math

import numpy as np
import torch

from bm2cp.models.camera.depth_bins import DepthBins
from bm2cp.models.depth.cooperative import (
    SOURCE_NEARBY, SOURCE_OWN, SOURCE_PREDICTED, CooperativeDepth, NearbyDepth, OwnDepth, PredictedDepth,
)
from bm2cp.models.depth.projection import project_min_depth
from bm2cp_testkit import camera_rig, pixel_ray_point, pose, random_points

H, W, S = 16, 24, 4
FH, FW = 4, 6


def test_projection_keeps_the_minimum_depth_per_feature_pixel_like_a_slow_reference():
    intr, c2l = camera_rig(1, 2, height=H, width=W, focal=12.0)
    l2c = torch.linalg.inv(c2l[0])
    pts = random_points(3000, seed=5, extent=20.0)
    got = project_min_depth(points=pts, lidar_to_cam=l2c, intrinsics=intr[0], image_size=(H, W),
                            feature_size=(FH, FW), stride=S)
    ref = np.full((2, FH, FW), np.inf)
    for m in range(2):
        e, k = l2c[m].double().numpy(), intr[0, m].double().numpy()
        for p in pts[:, :3].double().numpy():
            c = e[:3, :3] @ p + e[:3, 3]
            if c[2] <= 1e-6:
                continue
            u, v = (k @ c)[:2] / c[2]
            col, row = math.floor(u + 0.5), math.floor(v + 0.5)
            if 0 <= col < W and 0 <= row < H:
                ref[m, row // S, col // S] = min(ref[m, row // S, col // S], c[2])
    assert np.isfinite(ref).sum() > 10
    np.testing.assert_allclose(got.numpy(), ref, rtol=1e-5)


def _occlusion_scene():
    """Ego (agent 0) with one front camera; collaborator (agent 1) 6 m ahead-left, rotated 40 degrees.

    Feature pixels (row 1): col 1 only the collaborator sees (at 12 m); col 2 both (ego 20 m, collaborator 8 m);
    col 3 the ego sees twice (15 m and 25 m); col 4 nobody; col 5 the collaborator twice (30 m, 9 m).
    """
    intr, c2l = camera_rig(2, 1, height=H, width=W, focal=12.0)
    to_ego = torch.stack([torch.eye(4), pose(6.0, 4.0, math.radians(40.0))])
    row = 1 * S + 1.5

    def at(col, depth, du=0.0):
        return pixel_ray_point(intr[0, 0], c2l[0, 0], col * S + 1.5 + du, row, depth)

    ego_pts = torch.stack([at(2, 20.0), at(3, 25.0, 1.0), at(3, 15.0, -1.0)])
    coop_in_ego = torch.stack([at(1, 12.0), at(2, 8.0), at(5, 30.0), at(5, 9.0, 1.0)])
    coop_pts = (torch.linalg.inv(to_ego[1])[:3, :3] @ coop_in_ego.T + torch.linalg.inv(to_ego[1])[:3, 3:]).T
    pad = lambda p: torch.cat([p, torch.zeros(len(p), 1)], dim=1)  # noqa: E731
    return dict(points=[pad(ego_pts), pad(coop_pts)], has_lidar=torch.tensor([True, True]), to_ego=to_ego,
                record_len=torch.tensor([2]), intrinsics=intr, cam_to_lidar=c2l,
                cam_valid=torch.tensor([[True], [False]]), image_size=(H, W), feature_size=(FH, FW), stride=S)


def test_occluded_pixel_takes_the_collaborators_depth_only_in_mode_all():
    bins = DepthBins(d_min=2.0, d_max=50.0, num_bins=48)
    idx = lambda d: int(bins.index(torch.tensor(d)))  # noqa: E731
    scene = _occlusion_scene()
    sources = {"none": PredictedDepth(), "ego": OwnDepth(), "all": NearbyDepth()}
    res = {m: CooperativeDepth(bins=bins, sources=src)(**scene) for m, src in sources.items()}
    row = lambda t: t[0, 0, 1].tolist()  # noqa: E731  ego camera, feature row 1
    assert row(res["none"].bins) == [-1] * 6
    assert row(res["ego"].bins) == [-1, -1, idx(20.0), idx(15.0), -1, -1]
    assert row(res["all"].bins) == [-1, idx(12.0), idx(20.0), idx(15.0), -1, idx(9.0)]
    assert row(res["all"].source) == [SOURCE_PREDICTED, SOURCE_NEARBY, SOURCE_OWN, SOURCE_OWN, SOURCE_PREDICTED,
                                      SOURCE_NEARBY]
    # Pixels off row 1 have no depth at all; the depth-loss target of "none" is still the own projection.
    assert int((res["all"].bins >= 0).sum()) == 4
    assert torch.equal(res["none"].target, res["ego"].bins)
    assert torch.equal(res["all"].target, res["all"].bins)
    # The collaborator sent its 3 non-empty pixels (bins uint8, int64 indices); nothing moves in other modes.
    (msg,) = res["all"].messages[0]
    assert (msg.sender, msg.receiver, msg.kind) == (1, 0, "depth")
    assert sorted(msg.indices.tolist()) == [1 * FW + 1, 1 * FW + 2, 1 * FW + 5]
    assert msg.values.dtype == torch.uint8 and msg.num_elements == 6 and msg.num_bytes == 3 * 1 + 3 * 8
    assert res["ego"].messages == [[]] and res["none"].messages == [[]]


def test_share_with_ego_only_and_missing_lidar():
    bins = DepthBins(d_min=2.0, d_max=50.0, num_bins=48)
    scene = _occlusion_scene()
    scene["cam_valid"] = torch.tensor([[True], [True]])
    both = CooperativeDepth(bins=bins)(**scene)
    assert {(m.sender, m.receiver) for m in both.messages[0]} == {(1, 0), (0, 1)}
    ego_only = CooperativeDepth(bins=bins, sources=NearbyDepth(ego_only=True))(**scene)
    assert {(m.sender, m.receiver) for m in ego_only.messages[0]} == {(1, 0)}
    scene["points"] = [scene["points"][0], None]
    scene["has_lidar"] = torch.tensor([True, False])
    no_coop_lidar = CooperativeDepth(bins=bins)(**scene)
    assert {(m.sender, m.receiver) for m in no_coop_lidar.messages[0]} == {(0, 1)}
    assert int((no_coop_lidar.source[0] == SOURCE_NEARBY).sum()) == 0


def test_depth_loss_is_cross_entropy_on_target_pixels_only():
    from bm2cp.models.camera.depth_loss import depth_cross_entropy

    torch.manual_seed(0)
    logits = torch.randn(1, 2, 5, 2, 3, requires_grad=True)  # (A, N_cam, D, h, w)
    target = torch.full((1, 2, 2, 3), -1, dtype=torch.long)
    target[0, 0, 1, 2], target[0, 1, 0, 0] = 3, 0
    got = depth_cross_entropy(logits, target)
    ref = -(torch.log_softmax(logits[0, 0, :, 1, 2], 0)[3] + torch.log_softmax(logits[0, 1, :, 0, 0], 0)[0]) / 2
    assert torch.allclose(got, ref)
    got.backward()
    assert float(logits.grad[0, 0, :, 0, 0].abs().sum()) == 0.0 and float(logits.grad[0, 0, :, 1, 2].abs().sum()) > 0
    none = depth_cross_entropy(logits, torch.full_like(target, -1))
    assert float(none.detach()) == 0.0 and none.requires_grad


def test_table3b_variants_build_their_depth_sources():
    from bm2cp.models.zoo import build_model

    kinds = {name: type(build_model(name, {"scale": "lite"}).camera_encoder.depth.sources)
             for name in ("bm2cp", "bm2cp_depth_ego", "bm2cp_depth_none")}
    assert kinds == {"bm2cp": NearbyDepth, "bm2cp_depth_ego": OwnDepth, "bm2cp_depth_none": PredictedDepth}
    ego_only = build_model("bm2cp", {"scale": "lite", "camera": {"share_depth_with": "ego"}})
    assert ego_only.camera_encoder.depth.sources == NearbyDepth(ego_only=True)
