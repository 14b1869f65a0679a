"""The camera-value measurement: which GT boxes an ego camera sees, and which of those the ego LiDAR misses."""

import numpy as np

from bm2cp.data.types import AgentFrame, CameraView
import pytest

from bm2cp.data.camera_visibility import seen_by_camera, visible_pixels
from bm2cp.sim.camera_value import CameraValue, measure_agent

CV_TO_LIDAR = np.array([[0.0, 0.0, 1.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0.0, -1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]])
H, W, F = 150, 200, 100.0


def _box(x: float, y: float = 0.0) -> np.ndarray:
    return np.array([x, y, 0.0, 4.0, 1.8, 1.5, 0.0])


def _camera(depth: np.ndarray | None) -> CameraView:
    k = np.array([[F, 0.0, W / 2], [0.0, F, H / 2], [0.0, 0.0, 1.0]])
    return CameraView(name="camera0", image=np.zeros((H, W, 3), np.uint8), intrinsic=k, cam_to_lidar=CV_TO_LIDAR,
                      depth=depth)


def _depth_of_front_faces(boxes: np.ndarray) -> np.ndarray:
    """A depth image of the boxes' front faces (boxes ahead on the camera axis), 0 (sky) elsewhere."""
    d = np.zeros((H, W), np.float32)
    for b in sorted(boxes, key=lambda b: -b[0]):  # far first, near boxes overwrite
        z = b[0] - b[3] / 2
        u0, u1 = W / 2 - F * (b[1] + b[4] / 2) / z, W / 2 - F * (b[1] - b[4] / 2) / z
        v0, v1 = H / 2 - F * (b[2] + b[5] / 2) / z, H / 2 - F * (b[2] - b[5] / 2) / z
        d[int(np.ceil(v0)):int(np.floor(v1)) + 1, int(np.ceil(u0)):int(np.floor(u1)) + 1] = z
    return d


def test_seen_unless_occluded_behind_or_too_far():
    target = _box(20.0)
    wall = np.array([8.0, 0.0, 0.0, 0.2, 6.0, 4.0, 0.0])  # an occluder in front of the target
    boxes = np.stack([target, _box(-20.0), _box(60.0)])
    seen = seen_by_camera(_camera(_depth_of_front_faces(boxes[:1])), boxes)
    assert seen.tolist() == [True, False, False]
    hidden = seen_by_camera(_camera(_depth_of_front_faces(np.stack([target, wall]))), target[None])
    assert hidden.tolist() == [False]
    # Without a depth image only the centre test decides: the hidden box counts as seen.
    assert seen_by_camera(_camera(None), target[None]).tolist() == [True]
    assert seen_by_camera(_camera(None), np.zeros((0, 7))).shape == (0,)


def test_visible_pixels_count_what_the_depth_image_shows_of_each_box():
    near, far, behind = _box(10.0, 2.0), _box(40.0, -4.0), _box(-20.0)
    boxes = np.stack([near, far, behind])
    count = visible_pixels(_camera(_depth_of_front_faces(boxes[:2])), boxes)
    # the front face of a 1.8 x 1.5 m box at depth z covers about (F 1.8 / z) x (F 1.5 / z) pixels (its bottom
    # margin excluded); the box behind the camera shows none
    assert count[2] == 0 and count[0] > 4 * count[1] > 0
    assert abs(count[0] - (F * 1.8 / 8.0) * (F * 1.35 / 8.0)) < 0.25 * count[0]
    wall = np.array([8.0, 0.0, 0.0, 0.2, 6.0, 4.0, 0.0])
    assert visible_pixels(_camera(_depth_of_front_faces(np.stack([_box(20.0), wall]))), _box(20.0)[None])[0] == 0
    assert visible_pixels(_camera(_depth_of_front_faces(boxes[:1])), np.zeros((0, 7))).shape == (0,)
    with pytest.raises(ValueError, match="no depth image"):
        visible_pixels(_camera(None), boxes)


def test_measure_agent_counts_camera_only_boxes():
    dense, sparse, unseen = _box(15.0, -3.0), _box(30.0, 4.0), _box(-25.0)
    gt = np.stack([dense, sparse, unseen])
    rng = np.random.default_rng(0)
    pts = np.concatenate([dense[:3] + rng.uniform(-0.5, 0.5, (10, 3)), sparse[:3] + rng.uniform(-0.5, 0.5, (2, 3))])
    points = np.column_stack([pts, np.ones(len(pts))]).astype(np.float32)
    ego = AgentFrame(agent_id=0, lidar_pose=np.eye(4), points=points,
                     cameras=[_camera(_depth_of_front_faces(gt[:2]))])
    v = measure_agent(ego, gt)
    assert (v.frames, v.gt, v.camera_seen, v.camera_only, v.lidar_sparse) == (1, 3, 2, 1, 2)
    assert v.share_of_seen == 0.5 and abs(v.share_of_gt - 1 / 3) < 1e-12
    # Edge cases: no GT; no LiDAR (every box sparse); no camera (nothing seen).
    assert measure_agent(ego, np.zeros((0, 7))) == CameraValue(frames=1)
    no_lidar = measure_agent(AgentFrame(agent_id=0, lidar_pose=np.eye(4), points=None, cameras=ego.cameras), gt)
    assert (no_lidar.camera_seen, no_lidar.camera_only, no_lidar.lidar_sparse) == (2, 2, 3)
    no_cam = measure_agent(AgentFrame(agent_id=0, lidar_pose=np.eye(4), points=ego.points, cameras=None), gt)
    assert (no_cam.camera_seen, no_cam.camera_only) == (0, 0)
    total = CameraValue()
    total.add(v)
    total.add(no_lidar)
    assert (total.frames, total.camera_only) == (2, 3)
