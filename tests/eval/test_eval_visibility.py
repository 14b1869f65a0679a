"""bm2cp.eval.visibility on hand-made two-agent samples: who sees which box, relative yaw, grouped recall."""

from __future__ import annotations

import numpy as np

from bm2cp.data.sample import CooperativeSample
from bm2cp.data.types import AgentFrame
from bm2cp.eval.visibility import GroupRecall, box_visibility, detected, group_recall, table_row


def _pose(x: float, y: float, yaw_deg: float) -> np.ndarray:
    t = np.eye(4)
    c, s = np.cos(np.radians(yaw_deg)), np.sin(np.radians(yaw_deg))
    t[:2, :2] = [[c, -s], [s, c]]
    t[:2, 3] = (x, y)
    return t


def _cluster(centre_xy: tuple[float, float], n: int) -> np.ndarray:
    g = np.linspace(-0.4, 0.4, n)
    return np.stack([centre_xy[0] + g, centre_xy[1] + 0 * g, 0 * g - 1.0, 0 * g + 0.5], 1)


def _sample() -> CooperativeSample:
    # GT in the ego frame: A seen by the ego only, B by both, C by the collaborator only, D by nobody.
    gt = np.array([[5.0, 0, -1, 4, 2, 1.6, 0], [15, 0, -1, 4, 2, 1.6, 0], [25, 0, -1, 4, 2, 1.6, 0],
                   [35, 0, -1, 4, 2, 1.6, 0]])
    to_ego = _pose(20.0, 10.0, 90.0)  # collaborator -> ego
    inv = np.linalg.inv(to_ego)
    ego_pts = np.concatenate([_cluster((5, 0), 8), _cluster((15, 0), 6), _cluster((35, 0), 3)])
    other_ego_frame = np.concatenate([_cluster((15, 0), 7), _cluster((25, 0), 9)])
    other = other_ego_frame.copy()
    other[:, :3] = other_ego_frame[:, :3] @ inv[:3, :3].T + inv[:3, 3]
    agents = [AgentFrame(agent_id=0, lidar_pose=np.eye(4), points=ego_pts.astype(np.float32), cameras=None),
              AgentFrame(agent_id=1, lidar_pose=to_ego, points=other.astype(np.float32), cameras=None)]
    # The shared pose is noisy; visibility must use the clean one.
    noisy = np.stack([np.eye(4), _pose(23.0, 10.0, 80.0)])
    return CooperativeSample(scenario="s", timestamp=0, ego_id=0, agents=agents, to_ego=noisy,
                             to_ego_clean=np.stack([np.eye(4), to_ego]), gt_boxes=gt, gt_ids=np.arange(4))


def test_box_visibility_counts_groups_and_yaw() -> None:
    vis = box_visibility(_sample())
    np.testing.assert_array_equal(vis.ego_points, [8, 6, 0, 3])
    np.testing.assert_array_equal(vis.other_points, [0, 7, 9, 0])
    np.testing.assert_array_equal(vis.groups(5), [0, 1, 2, 3])
    np.testing.assert_allclose(vis.relative_yaw_deg, [0, 90, 90, 0], atol=1e-9)


def test_box_visibility_without_points_or_gt() -> None:
    s = _sample()
    s.agents[1] = AgentFrame(agent_id=1, lidar_pose=np.eye(4), points=None, cameras=None)
    vis = box_visibility(s)
    np.testing.assert_array_equal(vis.groups(5), [0, 0, 3, 3])
    s.gt_boxes = np.zeros((0, 7))
    assert box_visibility(s).groups(5).shape == (0,)


def test_detected_and_group_recall() -> None:
    s = _sample()
    vis = box_visibility(s)
    preds = np.array([[5.1, 0, -1, 4, 2, 1.6, 0], [15, 0.1, -1, 4, 2, 1.6, 0], [25, 3.0, -1, 4, 2, 1.6, 0]])
    scores = np.array([0.9, 0.1, 0.8])
    hit = detected(preds, scores, s.gt_boxes, iou_threshold=0.5, score_threshold=0.2)
    # B is covered only by a low-score box; C's box is 3 m off (no overlap).
    np.testing.assert_array_equal(hit, [True, False, False, False])
    r = group_recall([(preds, scores, s.gt_boxes, vis), (preds[:0], scores[:0], s.gt_boxes, vis)],
                     iou_threshold=0.5, score_threshold=0.05)
    np.testing.assert_array_equal(r.totals, [2, 2, 2, 2])
    np.testing.assert_array_equal(r.hits, [1, 1, 0, 0])
    np.testing.assert_array_equal(r.yaw_totals, [0, 2, 0])
    assert r.recall() == [0.5, 0.5, 0.0, 0.0] and r.yaw_recall() == [None, 0.5, None]
    # distances 5, 15, 25, 35 m: 0-20 m holds A (hit) and B, 20-35 m C, >= 35 m D; no camera in these samples
    np.testing.assert_array_equal(r.extra_totals, [0, 0, 4, 2, 2])
    np.testing.assert_array_equal(r.extra_hits, [0, 0, 2, 0, 0])
    assert table_row("m", r) == "| m | 50.0 | 50.0 | 0.0 | 0.0 |  | 50.0 |  |  |  | 50.0 | 0.0 | 0.0 |"
    assert GroupRecall.empty().recall() == [None] * 4


def test_camera_seen_with_few_ego_points() -> None:
    """A camera 20 m ahead sees C and D (5 and 15 m in front of it), on which the ego LiDAR has 0 and 3 points."""
    import dataclasses

    from bm2cp.data.types import CameraView

    s = _sample()
    cam = CameraView(name="camera0", image=np.zeros((96, 128, 3), np.uint8),
                     intrinsic=np.array([[60.0, 0, 64], [0, 60.0, 48], [0, 0, 1]]),
                     cam_to_lidar=np.array([[0, 0, 1, 20], [-1, 0, 0, 0], [0, -1, 0, 0], [0, 0, 0, 1.0]]))
    s.agents[0] = dataclasses.replace(s.agents[0], cameras=[cam])  # camera 20 m ahead of the LiDAR, looking +x
    vis = box_visibility(s)
    np.testing.assert_array_equal(vis.camera_seen, [False, False, True, True])
    np.testing.assert_array_equal(vis.extra(5)[0], [False, False, True, True])
    np.testing.assert_array_equal(vis.extra(3)[0], [False, False, True, False])  # D's 3 points are enough
    assert vis.camera_pixels is None  # no depth image: how much of a box is shown is unknown, that split empty
    np.testing.assert_array_equal(vis.extra(5)[1], [False] * 4)


def test_camera_pixel_split_keeps_boxes_shown_by_enough_pixels() -> None:
    import dataclasses

    from bm2cp.eval.visibility import CAMERA_PIXELS, box_visibility

    vis = dataclasses.replace(box_visibility(_sample()), camera_seen=np.array([True, True, True, True]),
                              camera_pixels=np.array([900, 10, CAMERA_PIXELS, CAMERA_PIXELS - 1]))
    # ego points 8, 6, 0, 3: A and B have enough; C is shown by exactly the threshold, D by one pixel less
    np.testing.assert_array_equal(vis.extra(5)[0], [False, False, True, True])
    np.testing.assert_array_equal(vis.extra(5)[1], [False, False, True, False])
