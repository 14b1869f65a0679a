"""Rotated NMS on hand-made cases and against a plain-Python greedy reference."""

from __future__ import annotations

import numpy as np
import torch

from bm2cp.geometry.iou import bev_iou
from bm2cp.geometry.nms import rotated_nms


def reference_nms(boxes: np.ndarray, scores: np.ndarray, thr: float) -> list[int]:
    iou = bev_iou(boxes, boxes)
    keep: list[int] = []
    for i in sorted(range(len(scores)), key=lambda k: (-scores[k], k)):
        if all(iou[i, j] <= thr for j in keep):
            keep.append(i)
    return keep


CLUSTERS = np.array([
    [0.0, 0, 0, 4, 2, 1.5, 0.0],
    [0.3, 0, 0, 4, 2, 1.5, 0.05],   # overlaps box 0 strongly
    [10.0, 0, 0, 4, 2, 1.5, 0.0],
    [10.1, 0.1, 0, 4, 2, 1.5, 1.6],  # same place as box 2 but turned 90 degrees: IoU ~ 0.33
    [30.0, 0, 0, 4, 2, 1.5, 0.0],
])
SCORES = np.array([0.9, 0.95, 0.3, 0.8, 0.1])


def test_hand_made_clusters():
    np.testing.assert_array_equal(rotated_nms(CLUSTERS, SCORES, 0.5), [1, 3, 2, 4])
    np.testing.assert_array_equal(rotated_nms(CLUSTERS, SCORES, 0.2), [1, 3, 4])
    np.testing.assert_array_equal(rotated_nms(CLUSTERS, SCORES, 0.5, max_out=2), [1, 3])
    np.testing.assert_array_equal(rotated_nms(CLUSTERS, SCORES, 1.0), [1, 0, 3, 2, 4])


def test_threshold_is_strict_and_touching_boxes_survive():
    boxes = np.array([[0.0, 0, 0, 2, 2, 1, 0], [1.0, 0, 0, 2, 2, 1, 0], [-2.0, 0, 0, 2, 2, 1, 0]])
    scores = np.array([0.9, 0.8, 0.7])
    np.testing.assert_array_equal(rotated_nms(boxes, scores, 1 / 3), [0, 1, 2])  # IoU exactly 1/3 is kept
    np.testing.assert_array_equal(rotated_nms(boxes, scores, 0.3), [0, 2])
    np.testing.assert_array_equal(rotated_nms(boxes, scores, 0.0), [0, 2])  # box 2 only touches box 0


def test_random_against_reference_and_torch():
    rng = np.random.default_rng(11)
    boxes = np.zeros((150, 7))
    boxes[:, :2] = rng.uniform(-15, 15, (150, 2))
    boxes[:, 3:6] = [4.0, 1.8, 1.5]
    boxes[:, 6] = rng.uniform(-3, 3, 150)
    scores = rng.uniform(0, 1, 150)
    scores[:10] = scores[10]  # ties keep the lower index first
    for thr in (0.0, 0.15, 0.5):
        keep = rotated_nms(boxes, scores, thr)
        assert keep.dtype == np.int64
        assert keep.tolist() == reference_nms(boxes, scores, thr)
    t = rotated_nms(torch.tensor(boxes, dtype=torch.float32), torch.tensor(scores, dtype=torch.float32), 0.15)
    assert t.dtype == torch.long and t.device == torch.device("cpu")
    assert t.tolist() == reference_nms(boxes, scores, 0.15)


def test_empty_input():
    assert rotated_nms(np.zeros((0, 7)), np.zeros(0), 0.1).shape == (0,)
    out = rotated_nms(torch.zeros((0, 7)), torch.zeros(0), 0.1)
    assert isinstance(out, torch.Tensor) and out.numel() == 0 and out.dtype == torch.long
