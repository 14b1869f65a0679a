import math

import pytest
import torch
import torch.nn.functional as F

from bm2cp.models.comm.importance import PRIOR, ImportanceHead, ImportanceLoss, box_footprint, importance_targets
from bm2cp.models.comm.preference import PreferenceCommunication
from bm2cp.models.parts import AgentFeatures, BEVGridSpec, CellModality, ModelOutput
from bm2cp.models.zoo import build_model
from bm2cp_testkit import make_batch

TINY = BEVGridSpec(pc_range=(-4.0, -2.0, -3.0, 4.0, 2.0, 1.0), voxel_size=(0.5, 0.5, 4.0))  # 8 x 16 cells


def _footprint_reference(boxes, grid):
    """Cell-by-cell float64 point-in-rotated-rectangle test."""
    out = torch.zeros(grid.shape, dtype=torch.bool)
    x0, y0 = grid.pc_range[0], grid.pc_range[1]
    vx, vy = grid.voxel_size[0], grid.voxel_size[1]
    for iy in range(grid.ny):
        for ix in range(grid.nx):
            px, py = x0 + (ix + 0.5) * vx, y0 + (iy + 0.5) * vy
            for x, y, _, l, w, _, yaw in boxes.double().tolist():
                dx, dy = px - x, py - y
                a = dx * math.cos(yaw) + dy * math.sin(yaw)
                b = -dx * math.sin(yaw) + dy * math.cos(yaw)
                if abs(a) <= l / 2 and abs(b) <= w / 2:
                    out[iy, ix] = True
    return out


def test_box_footprint_matches_a_float64_reference():
    boxes = torch.tensor([[0.3, 0.2, -1.0, 3.9, 1.6, 1.5, 0.7], [-2.9, -1.1, -1.0, 1.2, 0.6, 1.5, -2.0],
                          [3.8, 1.9, -1.0, 2.0, 2.0, 1.5, 0.0]])
    got = box_footprint(boxes, TINY)
    assert torch.equal(got, _footprint_reference(boxes, TINY))
    assert 0 < int(got.sum()) < TINY.nx * TINY.ny
    assert not box_footprint(torch.zeros(0, 7), TINY).any()  # no GT: no positive cell


def test_importance_head_starts_at_the_prior_not_at_one_half():
    head = ImportanceHead(channels=8)
    torch.manual_seed(0)
    p = torch.sigmoid(head(torch.zeros(2, 8, 4, 6)))
    assert torch.allclose(p, torch.full_like(p, PRIOR), atol=1e-6)


def test_bce_makes_the_importance_a_calibrated_probability():
    """Cells whose true object probability is sigmoid(2 f0): plain BCE recovers it (what makes 0.5 meaningful)."""
    g = torch.Generator().manual_seed(0)
    feats = torch.randn(256, 4, 6, 6, generator=g)
    true_p = torch.sigmoid(2.0 * feats[:, :1])
    target = (torch.rand(true_p.shape, generator=g) < true_p).float()
    torch.manual_seed(0)
    head = ImportanceHead(channels=4)
    opt = torch.optim.Adam(head.parameters(), lr=0.02)
    for _ in range(400):
        opt.zero_grad()
        F.binary_cross_entropy_with_logits(head(feats), target).backward()
        opt.step()
    with torch.no_grad():
        pred = torch.sigmoid(head(feats))
    assert float((pred - true_p).abs().mean()) < 0.08
    # reliability: in each predicted-probability bin the observed frequency matches the prediction
    for lo in (0.1, 0.3, 0.5, 0.7):
        sel = (pred >= lo) & (pred < lo + 0.2)
        assert sel.sum() > 100
        assert abs(float(target[sel].mean()) - float(pred[sel].mean())) < 0.05


def test_learned_importance_sends_a_collaborators_lidar_only_cells_on_objects():
    """With the head's probability above 0.5 on an object, LiDAR-only cells there are sent; background is not."""
    grid = TINY
    head = ImportanceHead(channels=3)
    with torch.no_grad():  # a head that reads channel 0 as the object evidence
        for p in head.parameters():
            p.zero_()
        head.net[0].weight[0, 0, 1, 1] = 1.0
        head.net[2].weight[0, 0] = 10.0
        head.net[2].bias.fill_(-5.0)
    obj = box_footprint(torch.tensor([[1.0, 0.0, -1.0, 3.9, 1.6, 1.5, 0.3]]), grid)
    bev = torch.zeros(2, 3, *grid.shape)
    bev[:, 0] = obj.float()
    modality = torch.full((2, 1, *grid.shape), int(CellModality.LIDAR))
    modality[:, :, 0, 0] = int(CellModality.HYBRID)  # one hybrid cell elsewhere: LiDAR cells use the 0.5 threshold
    feats = AgentFeatures(bev=bev, grid=grid, valid=torch.ones(2, dtype=torch.bool), occupancy=torch.ones(2, 1, *grid.shape),
                          modality=modality)
    comm = PreferenceCommunication(importance=head)
    assert not comm.needs_confidence
    out = comm(feats, record_len=torch.tensor([2]), to_ego=torch.eye(4).repeat(2, 1, 1), confidence=None)
    sent = out.mask[1, 0].bool()
    assert torch.equal(sent & ~obj, torch.zeros_like(obj).index_put_((torch.tensor([0]), torch.tensor([0])),
                                                                      torch.tensor(True)))
    assert bool(sent[obj].all())
    assert out.importance.shape == (2, 1, *grid.shape)


def test_importance_loss_on_agent_frames_and_in_the_model():
    batch = make_batch(record_len=(3,), num_cams=1, seed=1)
    model = build_model("bm2cp", {"scale": "lite"})
    out = model(batch)
    assert out.importance is not None and out.importance.shape[:2] == (3, 1)
    loss = model.loss(out, batch)
    assert "importance" in loss.terms and math.isfinite(loss.terms["importance"])
    loss.total.backward()
    grads = [p.grad for p in model.communication.importance.parameters()]
    assert all(g is not None and bool(g.abs().sum() > 0) for g in grads)


def test_importance_targets_are_in_each_agents_own_frame():
    grid = TINY
    batch = make_batch(record_len=(2,), num_cams=1, seed=2, gt_per_sample=1)
    batch.gt_boxes[0] = torch.tensor([[1.0, 0.5, -1.0, 2.0, 1.0, 1.5, 0.0]])
    shift = torch.eye(4)
    shift[0, 3] = 1.0  # collaborator 1 m ahead of the ego: the box sits at x = 0 in its frame
    batch.to_ego[1] = shift
    from bm2cp.models.agent_gt import agent_frame_gt

    gt = agent_frame_gt(batch, grid)
    t = importance_targets(gt, grid)
    assert torch.allclose(gt[1][0, :2], torch.tensor([0.0, 0.5]))
    assert torch.equal(t[0, 0, :, 2:], t[1, 0, :, :-2])  # the same footprint, 2 cells (1 m) further back
    loss = ImportanceLoss(weight=2.0, grid=grid)
    logits = torch.zeros(2, 1, *grid.shape, requires_grad=True)
    terms = loss(ModelOutput(head=None, messages=[[]], importance=logits), batch)
    assert terms["importance"].item() == pytest.approx(2.0 * math.log(2.0), rel=1e-6)
    assert loss(ModelOutput(head=None, messages=[[]]), batch) == {}
