import math

import pytest
import torch
import torch.nn.functional as F

from bm2cp.errors import ConfigError
from bm2cp.models.bm2cp_config import bm2cp_config
from bm2cp.models.fusion.modal_categories import preferred_category, voxel_categories
from bm2cp.models.fusion.modal_filter import CameraVoxelFilter, fourier_features
from bm2cp.models.fusion.modal_fusion import BiasedModalFusion, EqualModalFusion, SumModalFusion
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


def test_biased_fusion_per_category_soft_in_training_hard_in_eval():
    torch.manual_seed(0)
    fusion = BiasedModalFusion(channels=4, num_heads=2, token_grid=(1, 2))
    lidar, camera = _inputs()
    v_l, v_c = lidar.bev, camera.bev
    with torch.no_grad():
        out = fusion(lidar, camera)
        weight, _ = fusion.filter(lidar=v_l, lidar_occupied=lidar.occupancy > 0, camera=v_c,
                                  camera_only=out.modality == C_)
        fusion.eval()
        out_eval = fusion(lidar, camera)
    assert out.modality[0, 0].tolist() == [[H_, L, C_, N_], [H_, C_, N_, L]]
    for o in (out, out_eval):
        # LiDAR-only: identity; normal: zero.
        assert torch.equal(o.bev[0, :, 0, 1], v_l[0, :, 0, 1]) and torch.equal(o.bev[0, :, 1, 3], v_l[0, :, 1, 3])
        assert float(o.bev[0, :, 0, 3].abs().sum()) == 0.0 and float(o.bev[0, :, 1, 2].abs().sum()) == 0.0
        # Hybrid: v_L + W_C (ReLU(Conv(v_L)) * v_C) with 1x1 convs, by hand.
        for iy, ix in ((0, 0), (1, 0)):
            vl, vc = v_l[0, :, iy, ix], v_c[0, :, iy, ix]
            gate = torch.relu(fusion.gate.weight[:, :, 0, 0] @ vl + fusion.gate.bias)
            ref = vl + fusion.hybrid.weight[:, :, 0, 0] @ (gate * vc)
            assert torch.allclose(o.bev[0, :, iy, ix], ref, atol=1e-5)
    # Camera-only: weight * v_C in training, exactly 0 or v_C at evaluation (weight > 0.5).
    for iy, ix in ((0, 2), (1, 1)):
        w = weight[0, 0, iy, ix]
        assert torch.allclose(out.bev[0, :, iy, ix], w * v_c[0, :, iy, ix])
        assert torch.equal(out_eval.bev[0, :, iy, ix], v_c[0, :, iy, ix] if float(w) > 0.5 else torch.zeros(4))
    assert 0.0 <= float(weight.min()) and float(weight.max()) <= 1.0


def _filter_reference(f, lidar, occ, camera, cam_only):
    """Per-agent, per-cell float64 reference of the filter's weight (the module's Eq. in its docstring)."""
    f = f.double()
    a, c, ny, nx = camera.shape
    ref = torch.ones(a, ny, nx, dtype=torch.float64)
    ty, tx = f.token_grid
    h, dh = f.num_heads, f.head_dim
    for i in range(a):
        toks = []
        for wy in range(ty):
            for wx in range(tx):
                ys = range(math.floor(wy * ny / ty), math.ceil((wy + 1) * ny / ty))
                xs = range(math.floor(wx * nx / tx), math.ceil((wx + 1) * nx / tx))
                cells = [(y, x) for y in ys for x in xs if occ[i, 0, y, x]]
                if cells:
                    feat = torch.stack([lidar[i, :, y, x] for y, x in cells]).double().mean(0)
                    pos = torch.tensor([[(y + 0.5) / ny, (x + 0.5) / nx] for y, x in cells], dtype=torch.float64)
                    toks.append((feat, pos.mean(0)))
        if not toks:
            continue
        for y in range(ny):
            for x in range(nx):
                if not cam_only[i, 0, y, x]:
                    continue
                k = f.k(camera[i, :, y, x].double()).view(h, dh)
                p = torch.tensor([(y + 0.5) / ny, (x + 0.5) / nx], dtype=torch.float64)
                logits = []
                for head in range(h):
                    s = []
                    for feat, tp in toks:
                        q = f.q(feat).view(h, dh)[head]
                        d = p - tp
                        bias = sum(
                            f.position_gain[head, j0 + j] * torch.cos(math.pi * 2.0**j * d[axis])
                            for axis, j0 in ((0, 0), (1, f.freqs[0]))
                            for j in range(f.freqs[axis])
                        )
                        s.append(q @ k[head] / math.sqrt(dh) + bias)
                    logits.append(torch.logsumexp(torch.stack(s), 0) - math.log(len(toks)))
                ref[i, y, x] = torch.sigmoid(f.mix(torch.stack(logits)))[0]
    f.float()
    return ref


def test_camera_filter_padded_batch_matches_per_agent_float64_reference():
    torch.manual_seed(0)
    f = CameraVoxelFilter(channels=8, num_heads=2, token_grid=(2, 3))
    for p in f.parameters():  # away from the zero-key initialisation, so the feature scores count
        torch.nn.init.normal_(p, std=0.5)
    a, ny, nx = 4, 5, 7
    lidar = torch.randn(a, 8, ny, nx)
    occ = torch.rand(a, 1, ny, nx) > 0.6
    occ[1] = False  # agent without LiDAR tokens: camera cells kept
    camera = torch.randn(a, 8, ny, nx)
    cam_only = (~occ) & (torch.rand(a, 1, ny, nx) > 0.3)
    cam_only[2] = False  # agent without camera-only cells (the padding must not leak into it)
    cam_only[3] = (~occ[3]) & (torch.rand(1, ny, nx) > 0.8)  # fewer cells than the batch's maximum
    weight, mask = f(lidar=lidar, lidar_occupied=occ, camera=camera, camera_only=cam_only)
    ref = _filter_reference(f, lidar, occ, camera, cam_only)
    assert torch.allclose(weight[:, 0].double(), ref, atol=1e-5)
    assert torch.equal(weight[1], torch.ones_like(weight[1])) and torch.equal(weight[2], torch.ones_like(weight[2]))
    # Each agent's weights are independent of the others in the batch.
    single, _ = f(lidar=lidar[3:], lidar_occupied=occ[3:], camera=camera[3:], camera_only=cam_only[3:])
    assert torch.allclose(single, weight[3:], atol=1e-6)


def test_camera_filter_soft_in_training_hard_in_eval_and_every_parameter_trains():
    torch.manual_seed(0)
    f = CameraVoxelFilter(channels=8, num_heads=4, token_grid=(2, 2))
    lidar = torch.randn(2, 8, 4, 4)
    occ = torch.rand(2, 1, 4, 4) > 0.4
    camera = torch.randn(2, 8, 4, 4, requires_grad=True)
    cam_only = (~occ) & (torch.rand(2, 1, 4, 4) > 0.2)
    target = torch.randn(2, 8, 4, 4)
    opt = torch.optim.SGD(f.parameters(), lr=0.1)
    # The key projection starts at zero (a positional prior), so the queries train from the second step on.
    for step in range(2):
        opt.zero_grad()
        weight, mask = f(lidar=lidar, lidar_occupied=occ, camera=camera, camera_only=cam_only)
        assert torch.equal(mask, weight)
        F.mse_loss(mask * camera, target).backward()
        opt.step()
    for name, p in f.named_parameters():
        assert p.grad is not None and float(p.grad.abs().sum()) > 0.0, name
    assert float(camera.grad[cam_only.expand_as(camera)].abs().sum()) > 0.0
    f.eval()
    weight, mask = f(lidar=lidar, lidar_occupied=occ, camera=camera, camera_only=cam_only)
    assert set(mask.unique().tolist()) <= {0.0, 1.0} and torch.equal(mask, (weight > f.threshold).float())


# A seeded synthetic task: camera-only cells within 2 cells of LiDAR carry the target, those more than 5 cells from
# any LiDAR are noise from the same distribution, and a 1x1 head cannot tell them apart; only the filter can.
_NY, _NX, _C, _A = 16, 32, 8, 2
_SYNTH_GRID = BEVGridSpec(pc_range=(0.0, 0.0, -3.0, float(_NX), float(_NY), 1.0), voxel_size=(1.0, 1.0, 4.0))


def _synthetic_batch(g, readout):
    occ_l = torch.zeros(_A, 1, _NY, _NX, dtype=torch.bool)
    for a in range(_A):
        for _ in range(3):  # three 3 x 3 LiDAR objects per agent at random places
            y = int(torch.randint(0, _NY - 3, (1,), generator=g))
            x = int(torch.randint(0, _NX - 3, (1,), generator=g))
            occ_l[a, 0, y : y + 3, x : x + 3] = True

    def dilate(r):
        return F.max_pool2d(occ_l.float(), 2 * r + 1, 1, r) > 0

    near = dilate(2) & ~occ_l
    far = ~dilate(5) & (torch.rand(_A, 1, _NY, _NX, generator=g) < 0.3)
    v_l = torch.randn(_A, _C, _NY, _NX, generator=g) * occ_l
    v_c = torch.randn(_A, _C, _NY, _NX, generator=g) * (near | far)
    target = torch.einsum("c,achw->ahw", readout, v_l + v_c * near).unsqueeze(1)
    valid = torch.ones(_A, dtype=torch.bool)
    lidar = AgentFeatures(bev=v_l, grid=_SYNTH_GRID, valid=valid, occupancy=occ_l.float())
    camera = CameraFeatures(bev=v_c, grid=_SYNTH_GRID, valid=valid, occupancy=(near | far).float())
    return lidar, camera, target, near, far


def test_camera_filter_learns_to_keep_cells_near_lidar_and_drop_far_noise():
    torch.manual_seed(0)
    g = torch.Generator().manual_seed(0)
    readout = torch.randn(_C, generator=g)
    fusion = BiasedModalFusion(channels=_C, num_heads=2, token_grid=(4, 8))
    head = torch.nn.Conv2d(_C, 1, 1)
    opt = torch.optim.Adam([*fusion.parameters(), *head.parameters()], lr=1e-2)
    for _ in range(250):
        lidar, camera, target, _, _ = _synthetic_batch(g, readout)
        loss = F.mse_loss(head(fusion(lidar, camera).bev), target)
        opt.zero_grad()
        loss.backward()
        opt.step()
    fusion.eval()
    g_test = torch.Generator().manual_seed(1)
    kept = {"near": [], "far": []}
    with torch.no_grad():
        for _ in range(4):
            lidar, camera, _, near, far = _synthetic_batch(g_test, readout)
            alive = fusion(lidar, camera).bev.abs().sum(1, keepdim=True) > 0
            kept["near"].append(alive[near].float())
            kept["far"].append(alive[far].float())
    near_rate, far_rate = (float(torch.cat(kept[k]).mean()) for k in ("near", "far"))
    assert near_rate > 0.95 and far_rate < 0.1, (near_rate, far_rate)


def test_fourier_features_give_a_shift_invariant_kernel():
    p, q = torch.rand(5, 2, dtype=torch.float64), torch.rand(5, 2, dtype=torch.float64)
    freqs = (2, 3)
    dot = (fourier_features(p, freqs) * fourier_features(q, freqs)).sum(-1)
    d = p - q
    ref = sum(torch.cos(math.pi * 2.0**j * d[:, axis]) for axis in (0, 1) for j in range(freqs[axis]))
    assert torch.allclose(dot, ref)


def test_residual_hybrid_reduces_to_the_lidar_path_without_camera_features():
    torch.manual_seed(0)
    lidar, camera = _inputs()
    for fusion in (BiasedModalFusion(channels=4, num_heads=2, token_grid=(1, 2)), EqualModalFusion(channels=4)):
        lidar_only = fusion(lidar, None).bev
        # Camera valid and covering every cell (e.g. frustum coverage) but with zero features.
        blank = CameraFeatures(bev=torch.zeros_like(camera.bev), grid=GRID, valid=torch.tensor([True]),
                               occupancy=torch.ones_like(camera.occupancy))
        out = fusion(lidar, blank)
        assert (out.modality == H_).any()
        on_lidar = (lidar.occupancy > 0).expand_as(lidar_only)
        assert torch.equal(out.bev[on_lidar], lidar_only[on_lidar])
        assert torch.equal(lidar_only, lidar.bev)
        # With camera features the hybrid cells differ from the LiDAR path.
        out = fusion(lidar, camera)
        hybrid = (out.modality == H_).expand_as(lidar_only)
        assert not torch.allclose(out.bev[hybrid], lidar_only[hybrid])


def test_equal_none_and_missing_sensors():
    torch.manual_seed(0)
    lidar, camera = _inputs()
    equal = EqualModalFusion(channels=4)(lidar, camera)
    assert torch.equal(equal.bev[0, :, 0, 2], camera.bev[0, :, 0, 2])  # camera-only unfiltered
    assert torch.equal(equal.bev[0, :, 0, 1], lidar.bev[0, :, 0, 1])
    none = SumModalFusion(channels=4)(lidar, camera)
    assert torch.allclose(none.bev, lidar.bev + camera.bev)
    biased = BiasedModalFusion(channels=4, num_heads=2, token_grid=(1, 2))
    # No camera: only LiDAR / normal cells, LiDAR features by identity.
    out = biased(*_inputs(valid_c=False))
    assert set(out.modality.unique().tolist()) <= {L, N_} and torch.equal(out.bev, lidar.bev)
    out = biased(lidar, None)
    assert torch.equal(out.bev, lidar.bev) and out.valid.tolist() == [True]
    # No LiDAR: camera voxels pass unfiltered (no LiDAR tokens to guide them), in training and in evaluation.
    for training in (True, False):
        biased.train(training)
        out = biased(*_inputs(valid_l=False))
        assert set(out.modality.unique().tolist()) <= {C_, N_} and torch.equal(out.bev, camera.bev)
        out = biased(None, camera)
        assert torch.equal(out.bev, camera.bev)


def test_modal_settings_are_checked():
    for bad in ({"filter_threshold": 1.5}, {"token_grid": [0, 4]}, {"num_heads": 0}):
        with pytest.raises(ConfigError, match="modal"):
            bm2cp_config({"modal": bad})


def test_filter_scores_only_lifted_camera_cells_with_the_same_output_and_gradients():
    """Frustum-covered cells without any lifted feature are not scored; output and gradients do not change."""
    grid = BEVGridSpec(pc_range=(0.0, 0.0, -3.0, 16.0, 8.0, 1.0), voxel_size=(1.0, 1.0, 4.0))  # 8 x 16 cells
    g = torch.Generator().manual_seed(3)
    occ_l = (torch.rand(2, 1, 8, 16, generator=g) < 0.3).float()
    lifted = (torch.rand(2, 1, 8, 16, generator=g) < 0.3).float()
    lidar = AgentFeatures(bev=torch.randn(2, 4, 8, 16, generator=g) * occ_l, grid=grid,
                          valid=torch.ones(2, dtype=torch.bool), occupancy=occ_l)
    cam_bev = (torch.randn(2, 4, 8, 16, generator=g) * lifted).requires_grad_(True)
    camera = CameraFeatures(bev=cam_bev, grid=grid, valid=torch.ones(2, dtype=torch.bool),
                            occupancy=torch.ones(2, 1, 8, 16))  # the frustum covers every cell
    torch.manual_seed(0)
    fusion = BiasedModalFusion(channels=4, num_heads=2, token_grid=(2, 4)).train()
    seen = {}
    forward = fusion.filter.forward

    def spy(**kw):
        seen["cells"] = kw["camera_only"]
        return forward(**kw)

    fusion.filter.forward = spy
    out = fusion(lidar, camera).bev
    grads = torch.autograd.grad(out.square().sum(), [cam_bev, *fusion.parameters()], allow_unused=True)
    cam_only = (occ_l == 0)
    assert torch.equal(seen["cells"], cam_only & (lifted > 0))
    # reference: every camera-only cell scored
    v_l, v_c = lidar.bev, cam_bev
    _, mask = forward(lidar=v_l, lidar_occupied=occ_l > 0, camera=v_c, camera_only=cam_only)
    hybrid = (~cam_only).float()
    ref = hybrid * (v_l + fusion.hybrid(torch.relu(fusion.gate(v_l)) * v_c)) + cam_only.float() * mask * v_c
    ref_grads = torch.autograd.grad(ref.square().sum(), [cam_bev, *fusion.parameters()], allow_unused=True)
    assert torch.allclose(out, ref, atol=1e-6)
    for a, b in zip(grads, ref_grads):
        assert (a is None and b is None) or torch.allclose(a, b, atol=1e-6)
