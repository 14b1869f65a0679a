"""Rotated and axis-aligned BEV IoU against a per-pair shapely float64 reference and hand-computed cases."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch
from shapely.geometry import Polygon, box as shapely_box

from bm2cp.geometry.boxes import boxes_to_bev_corners
from bm2cp.geometry.iou import aligned_bev_iou, bev_iou, bev_iou_sparse


def shapely_iou(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Slow reference: one shapely polygon intersection per pair."""
    pa = [Polygon(c) for c in boxes_to_bev_corners(a)]
    pb = [Polygon(c) for c in boxes_to_bev_corners(b)]
    out = np.zeros((len(pa), len(pb)))
    for i, p in enumerate(pa):
        for j, q in enumerate(pb):
            union = p.union(q).area
            out[i, j] = p.intersection(q).area / union if union > 0 else 0.0
    return out


def random_boxes(rng: np.random.Generator, n: int, spread: float) -> np.ndarray:
    b = np.zeros((n, 7))
    b[:, :2] = rng.uniform(-spread, spread, (n, 2))
    b[:, 2] = rng.uniform(-2, 0, n)
    b[:, 3] = rng.uniform(0.3, 6, n)
    b[:, 4] = rng.uniform(0.3, 3, n)
    b[:, 5] = rng.uniform(1, 2, n)
    b[:, 6] = rng.uniform(-2 * math.pi, 2 * math.pi, n)
    return b


def one(x, y, l, w, yaw, z=0.0, h=1.0):
    return [x, y, z, l, w, h, yaw]


@pytest.mark.parametrize("spread", [1.0, 4.0, 30.0])
def test_random_rotated_against_shapely(spread):
    rng = np.random.default_rng(int(spread * 10))
    a, b = random_boxes(rng, 40, spread), random_boxes(rng, 35, spread)
    got = bev_iou(a, b)
    ref = shapely_iou(a, b)
    assert got.shape == (40, 35) and got.dtype == np.float64
    np.testing.assert_allclose(got, ref, atol=1e-9)


def test_far_from_origin_and_large_scale():
    rng = np.random.default_rng(7)
    a = random_boxes(rng, 20, 3.0)
    a[:, :2] += 5000.0
    b = a + np.concatenate([rng.normal(0, 0.5, (20, 2)), np.zeros((20, 4)), rng.normal(0, 0.3, (20, 1))], axis=1)
    np.testing.assert_allclose(bev_iou(a, b), shapely_iou(a, b), atol=1e-7)


def test_identical_boxes_give_one_and_ignore_z():
    boxes = np.array([one(0, 0, 4, 2, 0.3), one(5, 5, 1, 1, 0.0), one(-3, 2, 2, 5, math.pi / 2)])
    shifted = boxes.copy()
    shifted[:, 2] += 10.0
    shifted[:, 5] *= 3.0
    np.testing.assert_allclose(np.diag(bev_iou(boxes, shifted)), 1.0, atol=1e-12)
    # The same rectangle described with yaw + pi, or with l, w swapped and yaw + pi/2.
    alt = np.array([one(0, 0, 4, 2, 0.3 + math.pi), one(0, 0, 2, 4, 0.3 + math.pi / 2)])
    np.testing.assert_allclose(bev_iou(boxes[:1], alt), [[1.0, 1.0]], atol=1e-12)


def test_hand_computed_partial_overlaps():
    a = np.array([one(0, 0, 2, 2, 0.0)])
    b = np.array([
        one(1, 0, 2, 2, 0.0),          # half overlap: 2 / 6
        one(1, 1, 2, 2, 0.0),          # quarter overlap: 1 / 7
        one(0, 0, 2, 2, math.pi / 4),  # square rotated 45 deg: octagon overlap
        one(0, 0, 1, 1, 0.7),          # contained: 1 / 4
    ])
    octagon = 8 * (math.sqrt(2) - 1)  # intersection of two concentric 2x2 squares at 45 degrees
    expected = [2 / 6, 1 / 7, octagon / (8 - octagon), 0.25]
    np.testing.assert_allclose(bev_iou(a, b)[0], expected, atol=1e-12)
    np.testing.assert_allclose(bev_iou(b, a)[:, 0], expected, atol=1e-12)


def test_touching_and_disjoint_give_zero():
    a = np.array([one(0, 0, 2, 2, 0.0)])
    b = np.array([
        one(2, 0, 2, 2, 0.0),             # shares an edge
        one(2, 2, 2, 2, 0.0),             # shares a corner
        one(1 + math.sqrt(2), 0, 2, 2, math.pi / 4),  # a diamond touching the right edge with its corner
        one(10, 0, 2, 2, 0.3),            # far away
        one(2.6, 0, 2, 2, math.pi / 4),   # circles overlap (prefilter passes) but polygons are disjoint
    ])
    np.testing.assert_allclose(bev_iou(a, b), 0.0, atol=1e-12)


def test_zero_size_boxes_and_empty_inputs():
    a = np.array([one(0, 0, 0, 0, 0.0), one(0, 0, 4, 0, 0.2), one(0, 0, 4, 2, 0.0)])
    got = bev_iou(a, a)
    np.testing.assert_allclose(got[:2], 0.0)
    np.testing.assert_allclose(got[:, :2], 0.0)
    assert math.isclose(got[2, 2], 1.0)
    assert bev_iou(np.zeros((0, 7)), a).shape == (0, 3)
    assert bev_iou(a, np.zeros((0, 7))).shape == (3, 0)
    assert bev_iou(np.zeros((0, 7)), np.zeros((0, 7))).shape == (0, 0)


def test_torch_input_and_sparse_form_agree():
    rng = np.random.default_rng(8)
    a = random_boxes(rng, 30, 5.0)
    dense = bev_iou(a, a)
    np.testing.assert_allclose(bev_iou(torch.tensor(a), torch.tensor(a, dtype=torch.float32)), dense, atol=1e-5)
    ia, ib, iou = bev_iou_sparse(a, a, upper_only=True)
    assert (ia < ib).all()
    rebuilt = np.zeros_like(dense)
    rebuilt[ia, ib] = iou
    np.testing.assert_allclose(rebuilt, np.triu(dense, k=1), atol=1e-15)


def test_invalid_boxes_raise():
    with pytest.raises(ValueError):
        bev_iou(np.array([one(0, 0, -1, 2, 0)]), np.zeros((0, 7)))
    with pytest.raises(ValueError):
        bev_iou(np.array([one(np.nan, 0, 1, 2, 0)]), np.zeros((0, 7)))
    with pytest.raises(ValueError):
        bev_iou(np.zeros((2, 5)), np.zeros((2, 7)))


def test_aligned_iou_against_shapely_standup_boxes():
    rng = np.random.default_rng(9)
    a, b = random_boxes(rng, 15, 4.0), random_boxes(rng, 12, 4.0)
    ref = np.zeros((15, 12))
    for i, ca in enumerate(boxes_to_bev_corners(a)):
        pa = shapely_box(*ca.min(0), *ca.max(0))
        for j, cb in enumerate(boxes_to_bev_corners(b)):
            pb = shapely_box(*cb.min(0), *cb.max(0))
            ref[i, j] = pa.intersection(pb).area / pa.union(pb).area
    got = aligned_bev_iou(a, b)
    assert isinstance(got, np.ndarray) and got.dtype == np.float64
    np.testing.assert_allclose(got, ref, atol=1e-12)
    t = aligned_bev_iou(torch.tensor(a, dtype=torch.float32), torch.tensor(b, dtype=torch.float32))
    assert isinstance(t, torch.Tensor) and t.dtype == torch.float32 and t.shape == (15, 12)
    np.testing.assert_allclose(t.numpy(), ref, atol=1e-5)


def test_aligned_iou_hand_cases():
    anchors = np.array([one(0, 0, 4, 2, 0.0), one(0, 0, 4, 2, math.pi / 2)])
    gt = np.array([one(1, 0, 4, 2, 0.0)])
    np.testing.assert_allclose(aligned_bev_iou(anchors, gt)[:, 0], [6 / 10, 4 / 12], atol=1e-12)
    rect = np.array([[-2.0, -1.0, 2.0, 1.0]])  # (x1, y1, x2, y2) input form
    np.testing.assert_allclose(aligned_bev_iou(rect, anchors[:1]), [[1.0]])
    assert aligned_bev_iou(np.zeros((0, 7)), gt).shape == (0, 1)
    assert aligned_bev_iou(torch.zeros((0, 7)), torch.tensor(gt)).shape == (0, 1)
    np.testing.assert_allclose(aligned_bev_iou(np.array([one(0, 0, 0, 0, 0)]), np.array([one(0, 0, 0, 0, 0)])), 0.0)


def test_grid_aligned_degenerate_configurations_against_shapely():
    # Integer centres and sizes with yaw in multiples of 45 degrees: many exactly collinear, touching and
    # identical edges, the cases where polygon clipping with tolerances double-counts or drops area.
    rng = np.random.default_rng(12)
    n = 60
    boxes = np.zeros((n, 7))
    boxes[:, :2] = rng.integers(-3, 4, (n, 2))
    boxes[:, 3:5] = rng.integers(1, 4, (n, 2))
    boxes[:, 5] = 1.0
    boxes[:, 6] = rng.integers(-4, 5, n) * (math.pi / 4)
    np.testing.assert_allclose(bev_iou(boxes, boxes), shapely_iou(boxes, boxes), atol=1e-9)


def test_nearly_identical_and_thin_boxes():
    base = np.array([one(3, -2, 4, 2, 0.4)])
    tiny_turn = np.array([one(3, -2, 4, 2, 0.4 + 1e-9), one(3 + 1e-9, -2, 4, 2, 0.4), one(3, -2, 4, 2 - 1e-9, 0.4)])
    np.testing.assert_allclose(bev_iou(base, tiny_turn), 1.0, atol=1e-8)
    thin = np.array([one(0, 0, 10, 1e-4, 0.3), one(0, 0, 10, 1e-4, 0.3 + math.pi / 2)])
    np.testing.assert_allclose(bev_iou(thin, thin), shapely_iou(thin, thin), rtol=1e-6, atol=1e-12)
    assert bev_iou(thin, thin)[0, 1] > 0  # a 1e-8 m^2 crossing is an overlap, not noise


def test_prefilter_keeps_pairs_of_very_different_sizes():
    rng = np.random.default_rng(14)
    small = random_boxes(rng, 40, 40.0)
    big = np.array([one(0, 0, 100, 3, 0.05), one(-20, 10, 2, 60, 0.4), one(35, -30, 0.5, 0.5, 0.0)])
    np.testing.assert_allclose(bev_iou(big, small), shapely_iou(big, small), atol=1e-12)
    np.testing.assert_allclose(bev_iou(small, big), shapely_iou(small, big), atol=1e-12)
