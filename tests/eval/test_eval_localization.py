"""bm2cp.eval.localization: match errors in the GT box frame, against hand-computed values, and per group."""

from __future__ import annotations

import math

import numpy as np

from bm2cp.eval.localization import group_localization, localization_rows, match_boxes
from bm2cp.eval.visibility import BoxVisibility


def _box(x: float, y: float, yaw: float, length: float = 4.0, width: float = 2.0) -> list[float]:
    return [x, y, -1.0, length, width, 1.6, yaw]


def test_offsets_are_in_the_gt_box_frame_and_yaw_is_modulo_180() -> None:
    yaw = math.radians(30)
    gt = np.array([_box(10, 5, yaw), _box(-20, 0, 0)])
    along, across = 0.3, -0.2  # shift the first box along and across its own heading
    dx = along * math.cos(yaw) - across * math.sin(yaw)
    dy = along * math.sin(yaw) + across * math.cos(yaw)
    pred = np.array([_box(10 + dx, 5 + dy, yaw + math.pi + math.radians(4), 4.2, 1.9),  # flipped heading
                     _box(40, 40, 0)])  # overlaps nothing
    m = match_boxes(pred, np.array([0.9, 0.9]), gt)
    np.testing.assert_allclose(m.offset[0], [along, across], atol=1e-9)
    np.testing.assert_allclose(m.yaw_error_deg[0], 4.0, atol=1e-9)
    np.testing.assert_allclose(m.size_error[0], [0.2, -0.1], atol=1e-9)
    assert 0.5 < m.iou[0] < 1.0
    assert np.isnan(m.iou[1]) and np.isnan(m.offset[1]).all()


def test_score_threshold_and_empty_inputs() -> None:
    gt = np.array([_box(0, 0, 0)])
    assert np.isnan(match_boxes(np.array([_box(0, 0, 0)]), np.array([0.1]), gt).iou[0])  # below the score
    assert match_boxes(np.array([_box(0, 0, 0)]), np.array([0.5]), gt).iou[0] == 1.0
    assert match_boxes(np.zeros((0, 7)), np.zeros(0), gt).iou.shape == (1,)
    assert match_boxes(np.array([_box(0, 0, 0)]), np.array([0.5]), np.zeros((0, 7))).iou.shape == (0,)


def test_group_localization_splits_by_who_sees_the_box() -> None:
    gt = np.array([_box(5, 0, 0), _box(15, 0, 0), _box(25, 0, 0), _box(35, 0, 0)])
    vis = BoxVisibility(ego_points=np.array([9, 9, 0, 0]), other_points=np.array([0, 9, 9, 0]),
                        relative_yaw_deg=np.zeros(4), camera_seen=np.zeros(4, bool), distance=gt[:, 0])
    pred = np.array([_box(5, 0, 0), _box(15.4, 0, 0), _box(25, 0.3, 0)])  # exact, 0.4 along, 0.3 across
    groups = group_localization([(pred, np.ones(3), gt, vis)])
    by_name = {g.group: g for g in groups}
    assert by_name["ego only"].median_iou == 1.0 and by_name["ego only"].tight_share == 1.0
    np.testing.assert_allclose(by_name["ego and others"].mean_offset, (0.4, 0.0), atol=1e-9)
    np.testing.assert_allclose(by_name["others only"].mean_offset, (0.0, 0.3), atol=1e-9)
    np.testing.assert_allclose(by_name["others only"].median_centre_error, 0.3, atol=1e-9)
    assert by_name["nobody"].gt == 1 and by_name["nobody"].matched == 0 and math.isnan(by_name["nobody"].median_iou)
    rows = localization_rows("m", groups)
    assert len(rows) == 4 and rows[0].startswith("| m | ego only | 1 | 1 | 1.000 | 100.0 %")
