import torch

from bm2cp.models.fusion.modal_categories import preferred_category, voxel_categories
from bm2cp.models.fusion.modal_filter import CameraVoxelFilter, straight_through_threshold
from bm2cp.models.fusion.modal_fusion import BM2CPModalFusion
from bm2cp.models.parts import AgentFeatures, BEVGridSpec, CameraFeatures, CellModality

GRID = BEVGridSpec(pc_range=(0.0, 0.0, -3.0, 4.0, 2.0, 1.0), voxel_size=(1.0, 1.0, 4.0))  # 2 x 4 cells
L, C_, H_, N_ = (int(c) for c in (CellModality.LIDAR, CellModality.CAMERA, CellModality.HYBRID, CellModality.NORMAL))


def _feats(cls, occ, c=4, seed=0, valid=True):
    g = torch.Generator().manual_seed(seed)
    occ = torch.tensor(occ, dtype=torch.float32).view(1, 1, 2, 4)
    bev = torch.randn(1, c, 2, 4, generator=g) * occ
    return cls(bev=bev, grid=GRID, valid=torch.tensor([valid]), occupancy=occ)


def _inputs(valid_l=True, valid_c=True):
    lidar = _feats(AgentFeatures, [[1, 1, 0, 0], [1, 0, 0, 1]], seed=1, valid=valid_l)
    camera = _feats(CameraFeatures, [[1, 0, 1, 0], [1, 1, 0, 0]], seed=2, valid=valid_c)
    return lidar, camera


def test_voxel_categories_and_preferred_voxel_of_a_column():
    lidar = torch.tensor([True, True, False, False])
    camera = torch.tensor([True, False, True, False])
    assert voxel_categories(lidar, camera).tolist() == [H_, L, C_, N_]
    # Appendix B.2: {hybrid, camera, normal} -> hybrid; {LiDAR, normal, normal} -> LiDAR; {camera, normal} -> camera.
    cats = torch.tensor([[[H_, L, C_, N_], [C_, N_, N_, N_], [N_, N_, C_, N_]]])  # (1, Z=3, 4 cells)
    assert preferred_category(cats).reshape(-1).tolist() == [H_, L, C_, N_]


def test_biased_fusion_per_category():
    torch.manual_seed(0)
    fusion = BM2CPModalFusion(channels=4, strategy="biased", num_heads=2, token_grid=(1, 2))
    lidar, camera = _inputs()
    with torch.no_grad():
        out = fusion(lidar, camera)
    assert out.modality[0, 0].tolist() == [[H_, L, C_, N_], [H_, C_, N_, L]]
    v_l, v_c = lidar.bev, camera.bev
    # LiDAR-only: identity; normal: zero.
    assert torch.equal(out.bev[0, :, 0, 1], v_l[0, :, 0, 1]) and torch.equal(out.bev[0, :, 1, 3], v_l[0, :, 1, 3])
    assert float(out.bev[0, :, 0, 3].abs().sum()) == 0.0 and float(out.bev[0, :, 1, 2].abs().sum()) == 0.0
    # Hybrid: Conv([ReLU(Conv(v_L)) * v_C, v_L]) with 1x1 convs, by hand.
    for iy, ix in ((0, 0), (1, 0)):
        vl, vc = v_l[0, :, iy, ix], v_c[0, :, iy, ix]
        gate = torch.relu(fusion.gate.weight[:, :, 0, 0] @ vl + fusion.gate.bias)
        ref = fusion.hybrid.weight[:, :, 0, 0] @ torch.cat([gate * vc, vl]) + fusion.hybrid.bias
        assert torch.allclose(out.bev[0, :, iy, ix], ref, atol=1e-5)
    # Camera-only: exactly 0 or the camera feature, decided by the filter's weight > 0.5.
    with torch.no_grad():
        weight, _ = fusion.filter(lidar=v_l, lidar_occupied=lidar.occupancy > 0, camera=v_c,
                                  camera_only=out.modality == C_)
    for iy, ix in ((0, 2), (1, 1)):
        keep = float(weight[0, 0, iy, ix]) > 0.5
        assert torch.equal(out.bev[0, :, iy, ix], v_c[0, :, iy, ix] if keep else torch.zeros(4))
    assert 0.0 <= float(weight.min()) and float(weight.max()) <= 1.0


def test_camera_filter_threshold_is_hard_forward_and_trains_backward():
    torch.manual_seed(0)
    f = CameraVoxelFilter(channels=8, num_heads=4, token_grid=(2, 2))
    lidar = torch.randn(2, 8, 4, 4)
    occ = torch.rand(2, 1, 4, 4) > 0.4
    camera = torch.randn(2, 8, 4, 4, requires_grad=True)
    cam_only = (~occ) & (torch.rand(2, 1, 4, 4) > 0.2)
    weight, mask = f(lidar=lidar, lidar_occupied=occ, camera=camera, camera_only=cam_only)
    assert set(mask.detach().unique().tolist()) <= {0.0, 1.0}
    assert torch.equal(mask.detach(), (weight > 0.5).float())
    (mask * camera).sum().backward()
    for name in ("q.weight", "k.weight", "mix.weight", "mix.bias"):
        grad = dict(f.named_parameters())[name].grad
        assert grad is not None and float(grad.abs().sum()) > 0.0, name
    w = torch.tensor([0.2, 0.7], requires_grad=True)
    straight_through_threshold(w, 0.5).sum().backward()
    assert w.grad.tolist() == [1.0, 1.0]


def test_equal_none_and_missing_sensors():
    torch.manual_seed(0)
    lidar, camera = _inputs()
    equal = BM2CPModalFusion(channels=4, strategy="equal")(lidar, camera)
    assert torch.equal(equal.bev[0, :, 0, 2], camera.bev[0, :, 0, 2])  # camera-only unfiltered
    assert torch.equal(equal.bev[0, :, 0, 1], lidar.bev[0, :, 0, 1])
    none = BM2CPModalFusion(channels=4, strategy="none")(lidar, camera)
    assert torch.allclose(none.bev, lidar.bev + camera.bev)
    biased = BM2CPModalFusion(channels=4, strategy="biased", num_heads=2, token_grid=(1, 2))
    # No camera: only LiDAR / normal cells, LiDAR features by identity.
    out = biased(*_inputs(valid_c=False))
    assert set(out.modality.unique().tolist()) <= {L, N_} and torch.equal(out.bev, lidar.bev)
    out = biased(lidar, None)
    assert torch.equal(out.bev, lidar.bev) and out.valid.tolist() == [True]
    # No LiDAR: camera voxels pass unfiltered (no LiDAR tokens to guide them).
    out = biased(*_inputs(valid_l=False))
    assert set(out.modality.unique().tolist()) <= {C_, N_} and torch.equal(out.bev, camera.bev)
    out = biased(None, camera)
    assert torch.equal(out.bev, camera.bev)
