"""boxes.py against hand-made boxes and slow float64 references."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from bm2cp.geometry.boxes import (
    boxes_in_range,
    boxes_to_bev_corners,
    boxes_to_corners,
    corners_to_boxes,
    limit_period,
    points_in_boxes,
    transform_boxes,
)
from bm2cp.geometry.poses import pose_from_xyz_yaw, relative_transform


def random_boxes(rng: np.random.Generator, n: int) -> np.ndarray:
    b = np.zeros((n, 7))
    b[:, :3] = rng.uniform(-30, 30, (n, 3))
    b[:, 3:6] = rng.uniform(0.5, 6, (n, 3))
    b[:, 6] = rng.uniform(-math.pi, math.pi, n)
    return b


def test_corner_order_axis_aligned_box():
    corners = boxes_to_corners(np.array([[1.0, 2.0, 3.0, 4.0, 2.0, 1.0, 0.0]]))[0]
    expected = np.array([
        [3, 3, 2.5], [-1, 3, 2.5], [-1, 1, 2.5], [3, 1, 2.5],
        [3, 3, 3.5], [-1, 3, 3.5], [-1, 1, 3.5], [3, 1, 3.5],
    ])
    np.testing.assert_allclose(corners, expected)


def test_corner_order_rotated_is_ccw_and_heading_from_corner1_to_corner0():
    yaw = 0.7
    corners = boxes_to_corners(np.array([[0, 0, 0, 4.0, 2.0, 1.0, yaw]]))[0]
    heading = corners[0, :2] - corners[1, :2]
    assert math.isclose(math.atan2(heading[1], heading[0]), yaw, abs_tol=1e-12)
    bev = corners[:4, :2]
    signed_area = 0.5 * sum(bev[i, 0] * bev[(i + 1) % 4, 1] - bev[(i + 1) % 4, 0] * bev[i, 1] for i in range(4))
    assert math.isclose(signed_area, 8.0, rel_tol=1e-12)  # positive = counter-clockwise
    np.testing.assert_allclose(corners[4:, :2], corners[:4, :2])
    np.testing.assert_allclose(boxes_to_bev_corners(np.array([[0, 0, 0, 4.0, 2.0, 1.0, yaw]]))[0], bev)


def test_corners_match_slow_reference():
    rng = np.random.default_rng(1)
    boxes = random_boxes(rng, 20)
    corners = boxes_to_corners(boxes)
    for box, got in zip(boxes, corners):
        x, y, z, l, w, h, yaw = box
        rot = np.array([[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]])
        for k, (sx, sy, sz) in enumerate([(1, 1, -1), (-1, 1, -1), (-1, -1, -1), (1, -1, -1),
                                          (1, 1, 1), (-1, 1, 1), (-1, -1, 1), (1, -1, 1)]):
            xy = rot @ np.array([sx * l / 2, sy * w / 2]) + [x, y]
            np.testing.assert_allclose(got[k], [xy[0], xy[1], z + sz * h / 2], atol=1e-12)


def test_corners_to_boxes_round_trip_in_our_order():
    rng = np.random.default_rng(2)
    boxes = random_boxes(rng, 50)
    boxes[:5, 4] = boxes[:5, 3] + 1.0  # some boxes wider than long: still exact in our order
    fitted = corners_to_boxes(boxes_to_corners(boxes))
    np.testing.assert_allclose(fitted[:, :6], boxes[:, :6], atol=1e-9)
    np.testing.assert_allclose(np.cos(fitted[:, 6] - boxes[:, 6]), 1.0, atol=1e-12)


def test_corners_to_boxes_any_order_gives_same_solid_with_long_side_heading():
    rng = np.random.default_rng(3)
    boxes = random_boxes(rng, 30)
    corners = boxes_to_corners(boxes)
    shuffled = np.stack([c[rng.permutation(8)] for c in corners])
    fitted = corners_to_boxes(shuffled)
    assert (fitted[:, 3] >= fitted[:, 4]).all()
    assert ((fitted[:, 6] >= -math.pi / 2) & (fitted[:, 6] < math.pi / 2)).all()
    # Same solid: the corner sets coincide as sets.
    refit = boxes_to_corners(fitted)
    for a, b in zip(refit, corners):
        dist = np.linalg.norm(a[:, None] - b[None], axis=-1)
        assert dist.min(axis=1).max() < 1e-9
    np.testing.assert_allclose(np.sort(fitted[:, 3:5], axis=1), np.sort(boxes[:, 3:5], axis=1), atol=1e-9)


def test_corners_to_boxes_noisy_labels_close():
    rng = np.random.default_rng(4)
    boxes = random_boxes(rng, 10)
    boxes[:, 3], boxes[:, 4] = 4.5, 2.0
    noisy = boxes_to_corners(boxes)[:, rng.permutation(8)] + rng.normal(0, 0.01, (10, 8, 3))
    fitted = corners_to_boxes(noisy)
    np.testing.assert_allclose(fitted[:, :2], boxes[:, :2], atol=0.05)
    np.testing.assert_allclose(fitted[:, 3:5], boxes[:, 3:5], atol=0.06)
    assert np.abs(np.sin(fitted[:, 6] - boxes[:, 6])).max() < 0.03


def test_transform_boxes_matches_corner_transform_and_round_trips():
    rng = np.random.default_rng(5)
    boxes = random_boxes(rng, 25)
    pose_a = pose_from_xyz_yaw(10.0, -4.0, 1.5, 0.9)
    pose_b = pose_from_xyz_yaw(-3.0, 7.0, 0.2, -2.4)
    t_ab = relative_transform(pose_a, pose_b)
    moved = transform_boxes(boxes, t_ab)
    corners = boxes_to_corners(boxes)
    corners_b = corners @ t_ab[:3, :3].T + t_ab[:3, 3]
    np.testing.assert_allclose(boxes_to_corners(moved), corners_b, atol=1e-9)
    back = transform_boxes(moved, relative_transform(pose_b, pose_a))
    np.testing.assert_allclose(back[:, :6], boxes[:, :6], atol=1e-9)
    np.testing.assert_allclose(np.cos(back[:, 6] - boxes[:, 6]), 1.0, atol=1e-12)
    assert transform_boxes(np.zeros((0, 7)), t_ab).shape == (0, 7)


def test_transform_boxes_accepts_torch():
    boxes = torch.tensor([[1.0, 0.0, 0.0, 4.0, 2.0, 1.5, 0.0]])
    out = transform_boxes(boxes, pose_from_xyz_yaw(0, 0, 0, math.pi / 2))
    np.testing.assert_allclose(out[0], [0, 1, 0, 4, 2, 1.5, math.pi / 2], atol=1e-6)


def test_points_in_boxes_against_reference():
    rng = np.random.default_rng(6)
    boxes = random_boxes(rng, 6)
    pts = np.concatenate([rng.uniform(-35, 35, (3000, 3)), boxes[:, :3]], axis=0)
    got = points_in_boxes(pts, boxes)
    for j, (x, y, z, l, w, h, yaw) in enumerate(boxes):
        d = pts - [x, y, z]
        lx = d[:, 0] * math.cos(yaw) + d[:, 1] * math.sin(yaw)
        ly = -d[:, 0] * math.sin(yaw) + d[:, 1] * math.cos(yaw)
        ref = (np.abs(lx) <= l / 2) & (np.abs(ly) <= w / 2) & (np.abs(d[:, 2]) <= h / 2)
        np.testing.assert_array_equal(got[:, j], ref)
    assert got[-6:].diagonal().all()  # each centre is inside its own box
    assert points_in_boxes(np.zeros((0, 4)), boxes).shape == (0, 6)
    assert points_in_boxes(pts, np.zeros((0, 7))).shape == (len(pts), 0)


def test_boxes_in_range_modes():
    r = np.array([-10.0, -5.0, -3.0, 10.0, 5.0, 1.0])
    boxes = np.array([
        [0, 0, -1, 4, 2, 1.5, 0],      # fully inside
        [9.5, 0, -1, 4, 2, 1.5, 0],    # centre inside, front corners outside
        [12, 0, -1, 4, 2, 1.5, 0],     # outside
        [0, 0, 0.5, 4, 2, 1.5, 0],     # top corners above z_max
    ])
    np.testing.assert_array_equal(boxes_in_range(boxes, r), [True, False, False, False])
    np.testing.assert_array_equal(boxes_in_range(boxes, r, check_z=False), [True, False, False, True])
    np.testing.assert_array_equal(boxes_in_range(boxes, r, mode="center"), [True, True, False, True])
    with pytest.raises(ValueError):
        boxes_in_range(boxes, r, mode="corners")
    assert boxes_in_range(np.zeros((0, 7)), r).shape == (0,)


def test_limit_period_numpy_and_torch():
    vals = np.array([-7.0, -math.pi, 0.0, math.pi, 4.0, 10.0])
    out = limit_period(vals)
    assert ((out >= -math.pi) & (out < math.pi)).all()
    np.testing.assert_allclose(np.cos(out), np.cos(vals), atol=1e-12)
    assert math.isclose(float(limit_period(math.pi)), -math.pi)
    t = limit_period(torch.tensor(vals), offset=0.5, period=math.pi)
    assert isinstance(t, torch.Tensor)
    assert bool(((t >= -math.pi / 2) & (t < math.pi / 2)).all())
    np.testing.assert_allclose(np.tan(t.numpy()), np.tan(vals), atol=1e-9)


def test_bad_shapes_raise():
    with pytest.raises(ValueError):
        boxes_to_corners(np.zeros((3, 6)))
    with pytest.raises(ValueError):
        corners_to_boxes(np.zeros((2, 4, 3)))
    with pytest.raises(ValueError):
        transform_boxes(np.zeros((1, 7)), np.eye(3))


def test_transform_boxes_with_flip_and_uniform_scale_matches_corners():
    rng = np.random.default_rng(13)
    boxes = random_boxes(rng, 10)
    g = np.diag([1.0, -1.0, 1.0, 1.0]) @ pose_from_xyz_yaw(0, 0, 0, 0.5)
    g[:3, :3] *= 1.1
    moved = transform_boxes(boxes, g)
    np.testing.assert_allclose(moved[:, 3:6], boxes[:, 3:6] * 1.1, atol=1e-12)
    corners = boxes_to_corners(boxes) @ g[:3, :3].T + g[:3, 3]
    got = boxes_to_corners(moved)
    for a, b in zip(got, corners):  # a reflection reverses the corner order, so compare as point sets
        assert np.linalg.norm(a[:, None] - b[None], axis=-1).min(axis=1).max() < 1e-9


def test_points_in_boxes_chunked_equals_single_pass(monkeypatch):
    import bm2cp.geometry.boxes as boxes_module

    rng = np.random.default_rng(15)
    boxes = random_boxes(rng, 7)
    pts = rng.uniform(-35, 35, (500, 4)).astype(np.float32)
    whole = points_in_boxes(pts, boxes)
    monkeypatch.setattr(boxes_module, "_POINTS_CHUNK_ELEMENTS", 50)
    np.testing.assert_array_equal(points_in_boxes(pts, boxes), whole)
