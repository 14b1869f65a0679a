"""experiments/pose_prior_probe.py: the probed box floor raises each box's variance to it, never lowers it."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np

from bm2cp.models.robust.local_boxes import LocalBoxes

_spec = importlib.util.spec_from_file_location(
    "pose_prior_probe", Path(__file__).resolve().parents[1] / "experiments" / "pose_prior_probe.py")
probe = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(probe)


def test_floored_raises_small_variances_to_the_floor_and_keeps_larger_ones() -> None:
    boxes = np.array([[1.0, 2.0, 0.0, 4.0, 2.0, 1.5, 0.3], [5.0, -1.0, 0.0, 4.0, 2.0, 1.5, -1.0]])
    var = np.array([[1e-6, 0.5, 1e-6], [0.01, 1e-6, 0.2]])
    local = [LocalBoxes(boxes=boxes, scores=np.array([0.9, 0.5]), variances=var, cluster_sizes=np.array([3, 1])),
             None, LocalBoxes(boxes=np.zeros((0, 7)), scores=np.zeros(0), variances=np.zeros((0, 3)),
                              cluster_sizes=np.zeros(0, np.int64))]
    ego, none, empty = probe.floored(local, 0.25, 0.1)
    assert none is None and empty is None  # no sensor, or no box: no observation for the graph
    np.testing.assert_allclose(ego.variances, [[0.0625, 0.5, 0.01], [0.0625, 0.0625, 0.2]])
    np.testing.assert_allclose(ego.poses, boxes[:, [0, 1, 6]])
    assert local[0].variances[0, 0] == 1e-6  # the detections themselves are not changed
