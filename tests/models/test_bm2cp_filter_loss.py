"""The camera filter's class-balanced BCE (bm2cp.models.fusion.filter_loss) and its wiring into BM2CP."""

import torch
import torch.nn.functional as F

from bm2cp.models.comm.importance import box_footprint
from bm2cp.models.fusion.filter_loss import CameraFilterLoss, balanced_filter_bce, filter_targets
from bm2cp.models.fusion.modal_fusion import BiasedModalFusion
from bm2cp.models.parts import AgentFeatures, BEVGridSpec, CameraFeatures, CameraFilterResult
from bm2cp.models.zoo import build_model
from bm2cp_testkit import make_batch

GRID = BEVGridSpec(pc_range=(0.0, 0.0, -3.0, 16.0, 8.0, 1.0), voxel_size=(1.0, 1.0, 4.0))
TINY = {"camera": {"widths": [8, 16, 16], "head_channels": 16, "num_bins": 12, "depth_loss_weight": 1.0},
        "modal": {"token_grid": [4, 8], "filter_loss_weight": 1.0}}


def test_balanced_bce_against_a_float64_reference():
    g = torch.Generator().manual_seed(0)
    weight = torch.rand(2, 1, 8, 16, generator=g, dtype=torch.float64)
    scored = torch.rand(2, 1, 8, 16, generator=g) < 0.4
    target = ((torch.rand(2, 1, 8, 16, generator=g) < 0.2) & scored).double()
    got = balanced_filter_bce(CameraFilterResult(weight=weight, scored=scored, grid=GRID), target)
    pos, neg = [], []
    for w, s, t in zip(weight.flatten().tolist(), scored.flatten().tolist(), target.flatten().tolist()):
        if s:
            (pos if t == 1.0 else neg).append(-torch.log(torch.tensor(w if t == 1.0 else 1.0 - w, dtype=torch.float64)))
    ref = 0.5 * torch.stack(pos).mean() + 0.5 * torch.stack(neg).mean()
    assert torch.allclose(got, ref, atol=1e-9)
    # One class only: half its mean; nothing scored: an exact 0 that keeps the graph.
    only_neg = balanced_filter_bce(CameraFilterResult(weight=weight, scored=scored, grid=GRID), target * 0)
    assert torch.allclose(only_neg, 0.5 * F.binary_cross_entropy(weight[scored], target[scored] * 0))
    w = weight.clone().requires_grad_(True)
    none = balanced_filter_bce(CameraFilterResult(weight=w, scored=scored & False, grid=GRID), target)
    none.backward()
    assert float(none.detach()) == 0.0 and w.grad is not None


def test_targets_are_the_scored_cells_on_each_agents_gt_footprint():
    batch = make_batch(record_len=(2,), num_cams=1, gt_per_sample=2, seed=3)
    grid = BEVGridSpec(pc_range=(-51.2, -25.6, -3.0, 51.2, 25.6, 1.0), voxel_size=(0.8, 0.8, 4.0))
    ny, nx = grid.shape
    scored = torch.ones(2, 1, ny, nx, dtype=torch.bool)
    scored[1] = False
    target = filter_targets(CameraFilterResult(weight=torch.rand(2, 1, ny, nx), scored=scored, grid=grid), batch)
    assert torch.equal(target[0, 0] > 0, box_footprint(batch.gt_boxes[0], grid))
    assert float(target[0].sum()) > 0 and float(target[1].sum()) == 0  # agent 1 scored nothing


def _feats(occ, seed):
    g = torch.Generator().manual_seed(seed)
    bev = torch.randn(1, 8, *GRID.shape, generator=g) * occ
    return bev


def test_supervised_filter_learns_to_keep_object_cells_and_drop_background():
    """Camera-only cells on the 'object' carry one feature pattern, background ones another: the BCE alone
    teaches the filter to tell them apart (the hard test-time mask keeps object cells, drops background)."""
    torch.manual_seed(0)
    fusion = BiasedModalFusion(channels=8, num_heads=2, token_grid=(2, 4))
    opt = torch.optim.Adam(fusion.parameters(), lr=2e-2)
    ny, nx = GRID.shape
    occ_l = torch.zeros(1, 1, ny, nx, dtype=torch.bool)
    occ_l[..., 2:4, 2:5] = True
    obj = torch.zeros_like(occ_l)
    obj[..., 4:7, 8:11] = True
    cam_only = torch.zeros_like(occ_l)
    cam_only[..., 1:, 6:] = True
    pattern = torch.randn(8, generator=torch.Generator().manual_seed(9))
    valid = torch.ones(1, dtype=torch.bool)

    def inputs(seed):
        g = torch.Generator().manual_seed(seed)
        v_l = torch.randn(1, 8, ny, nx, generator=g) * occ_l
        v_c = (0.3 * torch.randn(1, 8, ny, nx, generator=g) + pattern.view(1, 8, 1, 1) * obj) * cam_only
        lidar = AgentFeatures(bev=v_l, grid=GRID, valid=valid, occupancy=occ_l.float())
        camera = CameraFeatures(bev=v_c, grid=GRID, valid=valid, occupancy=cam_only.float())
        return lidar, camera

    boxes = torch.tensor([[9.5, 5.5, 0.0, 3.0, 3.0, 1.5, 0.0]])
    assert torch.equal(box_footprint(boxes, GRID), obj[0, 0])
    for step in range(150):
        out = fusion(*inputs(step))
        res = out.camera_filter
        loss = balanced_filter_bce(res, (obj & res.scored).float())
        opt.zero_grad()
        loss.backward()
        opt.step()
    fusion.eval()
    with torch.no_grad():
        res = fusion(*inputs(1000)).camera_filter
    kept = res.weight > 0.5
    on, off = kept[obj & res.scored].float().mean(), kept[~obj & res.scored].float().mean()
    assert float(on) > 0.9 and float(off) < 0.1, (float(on), float(off))


def test_bm2cp_trains_its_filter_with_the_loss_and_reports_it():
    torch.manual_seed(0)
    model = build_model("bm2cp", TINY)
    assert any(isinstance(m, CameraFilterLoss) for m in model.modules())
    batch = make_batch(record_len=(3,), num_points=800, seed=7, gt_per_sample=4)
    model.train()
    out = model(batch)
    assert out.camera.camera_filter is not None and bool(out.camera.camera_filter.scored.any())
    loss = model.loss(out, batch)
    assert "camera_filter" in loss.terms and loss.terms["camera_filter"] > 0
    model.zero_grad()
    loss.total.backward()
    f = model.modal_fusion.filter
    # The key projection starts at zero (the filter's prior), so the query's first gradient is zero; the key's
    # is not, and after one step both train.
    assert float(f.k.weight.grad.abs().sum()) > 0
    torch.optim.SGD(model.parameters(), lr=0.1).step()
    model.zero_grad()
    model.loss(model(batch), batch).total.backward()
    assert float(f.q.weight.grad.abs().sum()) > 0 and float(f.k.weight.grad.abs().sum()) > 0
    # Off by weight 0; a constant 0 without cameras (the term stays in the logs, as the depth loss's).
    plain = build_model("bm2cp", {**TINY, "modal": {"token_grid": [4, 8], "filter_loss_weight": 0.0}})
    assert "camera_filter" not in plain.loss(plain(batch), batch).terms
    lidar_only = make_batch(record_len=(2,), camera=[False, False], num_points=600, seed=2)
    assert model.loss(model(lidar_only), lidar_only).terms["camera_filter"] == 0.0  # nothing scored: a 0 term
