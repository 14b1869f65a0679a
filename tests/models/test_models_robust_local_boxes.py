"""Local boxes for pose correction: NMS clusters, their uncertainty, and the single-agent LiDAR-only detection."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from bm2cp.geometry.iou import bev_iou
from bm2cp.geometry.nms import rotated_nms
from bm2cp.models.robust.local_boxes import LocalBoxesConfig, cluster_variances, detect_local, nms_clusters
from bm2cp.models.zoo import build_model

from models_synth import TINY, add_front_cameras, make_batch, make_sample

CAR = (0.0, 3.9, 1.6, 1.5)  # z, l, w, h
FLOOR = LocalBoxesConfig()


def car(x: float, y: float, yaw: float = 0.0) -> list[float]:
    return [x, y, CAR[0], CAR[1], CAR[2], CAR[3], yaw]


def test_cluster_variances_are_the_weighted_spread_of_the_suppressed_candidates():
    boxes = np.array([car(0, 0), car(0.3, 0, 0.05), car(-0.3, 0.1, -0.05), car(0, 0, math.pi + 0.02),  # A + 3
                      car(10, 0), car(10.4, 0.2),  # B + 1
                      car(0, 20)])  # C alone
    scores = np.array([0.9, 0.6, 0.5, 0.4, 0.8, 0.3, 0.7])
    keep, owner = nms_clusters(boxes, scores, iou_threshold=0.15)
    assert keep.tolist() == [0, 4, 6] and owner.tolist() == [0, 0, 0, 0, 1, 1, 2]
    var, sizes = cluster_variances(boxes, scores, keep, owner, floor_xy_std=0.05, floor_yaw_std=0.01)
    assert sizes.tolist() == [4, 2, 1]
    w = scores[:4]
    d = np.array([[0, 0, 0], [0.3, 0, 0.05], [-0.3, 0.1, -0.05], [0, 0, 0.02]])  # the flipped box: 0.02 rad
    expected = ((d - (w[:, None] * d).sum(0) / w.sum()) ** 2 * w[:, None]).sum(0) / w.sum()
    np.testing.assert_allclose(var[0], np.maximum(expected, [0.05 ** 2, 0.05 ** 2, 0.01 ** 2]))
    assert var[0, 0] > 0.05 ** 2 and var[0, 2] < 0.05 ** 2  # x spread is real; a half-turn flip is no spread
    wb = scores[[4, 5]]
    np.testing.assert_allclose(var[1, 0], wb[0] * wb[1] * 0.4 ** 2 / wb.sum() ** 2)
    np.testing.assert_allclose(var[2], [0.05 ** 2, 0.05 ** 2, 0.01 ** 2])  # a lone box gets the floors


def test_owner_is_the_box_greedy_nms_suppressed_it_with():
    rng = np.random.default_rng(0)
    boxes = np.array([car(*rng.uniform(-6, 6, 2), rng.uniform(-math.pi, math.pi)) for _ in range(60)])
    scores = rng.uniform(0.2, 1.0, 60)
    keep, owner = nms_clusters(boxes, scores, iou_threshold=0.15, max_out=8)
    np.testing.assert_array_equal(keep, rotated_nms(boxes, scores, 0.15, max_out=8))
    # reference: visit by score; the first kept box overlapping a later candidate takes it
    iou, ref, kept = bev_iou(boxes, boxes), np.full(60, -1), []
    for i in np.argsort(-scores, kind="stable"):
        hit = [k for k, j in enumerate(kept) if iou[j, i] > 0.15]
        if hit:
            ref[i] = hit[0]
        elif len(kept) < 8:
            ref[i] = len(kept)
            kept.append(i)
    np.testing.assert_array_equal(owner, ref)
    assert (owner == -1).any()  # candidates beyond max_out have no owner


def _fake_head(model, cells: dict[int, list[tuple[int, int, float]]]):
    """Replace the head's maps: logit -10 everywhere, ``cells[agent]`` = (iy, ix, logit) on anchor 0, zero residuals."""
    real = model.head.forward

    def forward(bev, grid):
        out = real(bev, grid)
        out.cls_logits = torch.full_like(out.cls_logits, -10.0)
        out.box_reg = torch.zeros_like(out.box_reg)
        for a, items in cells.items():
            for iy, ix, logit in items:
                out.cls_logits[a, 0, iy, ix] = logit
        return out

    model.head.forward = forward


@pytest.fixture(scope="module")
def bm2cp_model():
    torch.manual_seed(0)
    params = {**TINY, "camera": {"widths": [8, 16, 16], "head_channels": 16, "num_bins": 12},
              "modal": {"token_grid": [4, 8]}}
    return build_model("bm2cp", params).eval()


def test_bm2cp_detects_each_agent_alone_from_lidar_with_cluster_uncertainty(bm2cp_model):
    model = bm2cp_model
    rng = np.random.default_rng(0)
    batch = add_front_cameras(make_batch([make_sample(rng, num_agents=3, num_boxes=2, no_lidar_agents=(2,))]))
    # agent 0: a cluster of three anchors along x (0.8 m apart) and a weak box below min_score; agent 1: a lone box
    _fake_head(model, {0: [(20, 40, 3.0), (20, 39, 1.0), (20, 41, 1.0), (5, 10, -1.0)], 1: [(30, 60, 2.0)],
                       2: [(10, 10, 3.0)]})
    seen = []
    real_camera = model.camera_encoder.forward
    model.camera_encoder.forward = lambda b, **kw: seen.append((b.cameras, b.batch_size)) or real_camera(b, **kw)
    try:
        local = detect_local(model, batch, config=LocalBoxesConfig(min_score=0.3))
        assert [None if d is None else len(d) for d in detect_local(model, batch)] == [2, 1, None]  # no min_score
    finally:
        del model.camera_encoder.forward, model.head.forward
    assert seen == [(None, 3)] * 2  # LiDAR-only (missing-camera path), every agent its own sample
    assert local[2] is None  # no LiDAR: no boxes, no part in the graph
    a0, a1 = local[0], local[1]
    grid = model.head.grid
    centre = lambda iy, ix: (grid.pc_range[0] + (ix + 0.5) * 0.8, grid.pc_range[1] + (iy + 0.5) * 0.8)
    assert len(a0) == 1 and len(a1) == 1  # the 0.27-score box is below min_score 0.3
    np.testing.assert_allclose(a0.boxes[0, :2], centre(20, 40), atol=1e-5)
    np.testing.assert_allclose(a1.boxes[0, :2], centre(30, 60), atol=1e-5)
    assert a0.cluster_sizes.tolist() == [3] and a1.cluster_sizes.tolist() == [1]
    s_hi, s_lo = 1 / (1 + math.exp(-3.0)), 1 / (1 + math.exp(-1.0))
    var_x = 2 * s_lo * 0.8 ** 2 / (s_hi + 2 * s_lo)
    np.testing.assert_allclose(a0.variances[0], [var_x, FLOOR.floor_xy_std ** 2, FLOOR.floor_yaw_std ** 2], rtol=1e-5)
    np.testing.assert_allclose(a1.variances[0], [FLOOR.floor_xy_std ** 2] * 2 + [FLOOR.floor_yaw_std ** 2])
    assert a0.payload().shape == (1, 6) and a0.graph_boxes().poses.shape == (1, 3)


def test_camera_only_model_detects_from_its_own_cameras():
    torch.manual_seed(0)
    model = build_model("bm2cp", {**TINY, "camera": {"widths": [8, 16, 16], "head_channels": 16, "num_bins": 12},
                                  "modal": {"token_grid": [4, 8]}}).eval()
    model.lidar_encoder = None  # what a camera-only model looks like to detect_local
    rng = np.random.default_rng(1)
    batch = add_front_cameras(make_batch([make_sample(rng, num_agents=2, num_boxes=1)]))
    _fake_head(model, {0: [(20, 40, 3.0)], 1: [(20, 40, 3.0)]})
    try:
        local = detect_local(model, batch)
    finally:
        del model.head.forward
    assert [len(d) for d in local] == [1, 1]
