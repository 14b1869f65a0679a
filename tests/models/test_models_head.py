"""Anchors, target assignment, box coder, losses and decoding of the anchor head."""

from __future__ import annotations

import math

import numpy as np
import torch

from bm2cp.models.heads.anchor_head import AnchorHead
from bm2cp.models.heads.anchors import decode_boxes, encode_boxes, make_anchors
from bm2cp.models.heads.losses import sigmoid_focal_loss, sin_difference, smooth_l1
from bm2cp.models.heads.targets import IGNORE, NEGATIVE, POSITIVE, assign_targets
from bm2cp.models.parts import BEVGridSpec, HeadOutput

GRID = BEVGridSpec(pc_range=(-8.0, -4.0, -3.0, 8.0, 4.0, 1.0), voxel_size=(0.8, 0.8, 4.0))  # 20 x 10


def test_anchor_layout_matches_cell_centres():
    a = make_anchors(GRID)
    assert a.shape == (10, 20, 2, 7)
    np.testing.assert_allclose(a[3, 5, 1].numpy(), [-8 + 5.5 * 0.8, -4 + 3.5 * 0.8, -1.0, 3.9, 1.6, 1.56, math.pi / 2], rtol=1e-6)


def test_targets_on_hand_made_boxes():
    anchors = make_anchors(GRID).reshape(-1, 7)
    # GT 0 sits exactly on the yaw-0 anchor of cell (iy=5, ix=10); GT 1 is rotated 90 deg and offset.
    c0 = anchors.reshape(10, 20, 2, 7)[5, 10, 0]
    gt = torch.stack([c0.clone(), torch.tensor([-5.0, -1.7, -0.9, 4.2, 1.8, 1.5, math.pi / 2 + 0.1])])
    t = assign_targets(anchors, gt)
    from bm2cp.geometry.iou import aligned_bev_iou

    iou = aligned_bev_iou(anchors.double(), gt.double()).numpy()
    best = iou.max(1)
    # Reference rules, anchor by anchor.
    expect = np.where(best < 0.45, NEGATIVE, IGNORE)
    expect[best > 0.6] = POSITIVE
    for m in range(2):
        expect[iou[:, m] == iou[:, m].max()] = POSITIVE
    assert (t.labels.numpy() == expect).all()
    assert t.labels[(5 * 20 + 10) * 2] == POSITIVE and t.matched[(5 * 20 + 10) * 2] == 0
    assert torch.allclose(t.box_targets[(5 * 20 + 10) * 2], torch.zeros(7), atol=1e-6)
    pos1 = (t.matched == 1).nonzero().reshape(-1)
    assert pos1.numel() >= 1  # the rotated GT gets at least its best anchor
    assert (anchors[pos1, 6] == math.pi / 2).all()  # matched by yaw-90 anchors (standup IoU)
    assert (t.dir_targets[pos1] == 0).all()  # yaw 1.67 - pi/4 in [0, pi) -> bin 0
    assert (t.box_targets[t.labels != POSITIVE] == 0).all()


def test_no_gt_makes_all_anchors_negative():
    anchors = make_anchors(GRID).reshape(-1, 7)
    t = assign_targets(anchors, torch.zeros((0, 7)))
    assert (t.labels == NEGATIVE).all() and (t.matched == -1).all()


def test_box_coder_round_trip():
    g = torch.Generator().manual_seed(0)
    anchors = make_anchors(GRID).reshape(-1, 7)[:50]
    boxes = anchors + torch.randn(50, 7, generator=g) * torch.tensor([1.0, 1.0, 0.3, 0.2, 0.1, 0.1, 0.5])
    enc = encode_boxes(boxes, anchors)
    d = math.hypot(3.9, 1.6)
    assert torch.allclose(enc[:, 0], (boxes[:, 0] - anchors[:, 0]) / d)
    assert torch.allclose(enc[:, 3], torch.log(boxes[:, 3] / 3.9))
    assert torch.allclose(decode_boxes(enc, anchors), boxes, atol=1e-5)


def test_losses_against_formulas():
    x = torch.tensor([-2.0, 0.0, 3.0], dtype=torch.float64)
    y = torch.tensor([1.0, 0.0, 0.0], dtype=torch.float64)
    p = torch.sigmoid(x)
    ref = torch.where(y > 0, -0.25 * (1 - p) ** 2 * torch.log(p), -0.75 * p**2 * torch.log(1 - p))
    assert torch.allclose(sigmoid_focal_loss(x, y), ref)
    d = torch.tensor([0.05, -0.5])
    assert torch.allclose(smooth_l1(d, beta=1 / 9), torch.tensor([0.5 * 0.05**2 * 9, 0.5 - 0.5 / 9]))
    a, b = torch.zeros(1, 7), torch.zeros(1, 7)
    a[0, 6], b[0, 6] = 0.3, 0.3 + math.pi  # a pi flip costs nothing in the regression loss
    pa, pb = sin_difference(a, b)
    assert torch.allclose(pa - pb, torch.zeros(1, 7), atol=1e-6)


def test_head_decodes_its_own_targets():
    """Logits and residuals written from targets decode back to the GT boxes (yaw via direction bins)."""
    head = AnchorHead(in_channels=8, grid=GRID)
    gt = torch.tensor([[2.1, 1.3, -0.9, 4.1, 1.7, 1.5, 2.8], [-4.0, -1.0, -1.1, 3.8, 1.6, 1.6, -0.4]])
    t = assign_targets(head.anchors, gt)
    best = torch.zeros(head.anchors.shape[0], dtype=torch.bool)
    for m in range(2):
        idx = (t.matched == m).nonzero().reshape(-1)
        best[idx[0]] = True  # one confident anchor per GT
    k, ny, nx = 2, 10, 20
    cls = torch.where(best, 5.0, -5.0).view(ny, nx, k).permute(2, 0, 1)[None]
    reg = t.box_targets.view(ny, nx, k, 7).permute(2, 3, 0, 1).reshape(1, 7 * k, ny, nx)
    dirl = torch.nn.functional.one_hot(t.dir_targets, 2).float().mul(10).view(ny, nx, k, 2).permute(2, 3, 0, 1)
    out = HeadOutput(cls_logits=cls, box_reg=reg, dir_logits=dirl.reshape(1, 2 * k, ny, nx), grid=GRID)
    det = head.decode(out)[0]
    assert len(det) == 2
    order = torch.argsort(det.boxes[:, 0], descending=True)
    assert torch.allclose(det.boxes[order], gt, atol=1e-4)
    loss = head.loss(out, [gt])
    assert loss.terms["reg"] < 1e-6 and loss.total.requires_grad is False
