"""Agent-object pose graph on hand-made scenes: 3 agents, 6 objects, known pose noise on x, y and yaw."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bm2cp.geometry.poses import pose_from_xyz_yaw
from bm2cp.models.robust.association import associate
from bm2cp.models.robust.pose_graph import (
    AgentBoxes,
    PoseGraphConfig,
    compose,
    matrix_with_se2,
    se2_from_matrix,
    solve_pose_graph,
)

TRUE = np.array([[0.0, 0.0, 0.0], [12.0, -5.0, 0.3], [-10.0, 8.0, -0.5]])  # agent -> ego (x, y, yaw)
NOISE = np.array([[0.0, 0.0, 0.0], [0.6, -0.5, math.radians(2.0)], [-0.4, 0.7, math.radians(-1.5)]])
OBS_STD = (0.1, math.radians(1.0))  # detector noise on box x, y and yaw


def matrices(xi: np.ndarray) -> np.ndarray:
    return np.stack([pose_from_xyz_yaw(x, y, 0.0, yaw) for x, y, yaw in xi])


def inverse(xi: np.ndarray) -> np.ndarray:
    c, s = math.cos(xi[2]), math.sin(xi[2])
    return np.array([-c * xi[0] - s * xi[1], s * xi[0] - c * xi[1], -xi[2]])


def scene(seed: int = 0, *, visible: dict[int, list[int]] | None = None):
    """(true to_ego, shared to_ego, observations): 6 objects in the ego frame seen by every agent in its own
    frame with OBS_STD noise (``visible``: agent -> object indices it sees; default all)."""
    rng = np.random.default_rng(seed)
    objects = np.zeros((0, 3))
    while len(objects) < 6:  # cars at least 4 m apart
        o = np.array([rng.uniform(-25, 25), rng.uniform(-15, 15), rng.uniform(-math.pi, math.pi)])
        if np.all(np.hypot(*(objects[:, :2] - o[:2]).T) >= 4.0):
            objects = np.vstack([objects, o])
    obs = []
    for a in range(3):
        seen = objects[(visible or {}).get(a, list(range(6)))]
        local = compose(np.tile(inverse(TRUE[a]), (len(seen), 1)), seen)
        local += rng.normal(size=local.shape) * np.array([OBS_STD[0], OBS_STD[0], OBS_STD[1]])
        var = np.tile([OBS_STD[0] ** 2, OBS_STD[0] ** 2, OBS_STD[1] ** 2], (len(seen), 1))
        obs.append(AgentBoxes(poses=local, variances=var))
    return matrices(TRUE), matrices(TRUE + NOISE), obs


def errors(to_ego: np.ndarray, true: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    d = se2_from_matrix(to_ego) - se2_from_matrix(true)
    return np.hypot(d[:, 0], d[:, 1]), np.abs(d[:, 2])


def test_corrected_poses_are_far_closer_than_the_noise():
    true, shared, obs = scene()
    result = solve_pose_graph(shared, obs)
    xy_before, yaw_before = errors(shared, true)
    xy_after, yaw_after = errors(result.to_ego, true)
    # before: 0.78 / 0.81 m and 2.0 / 1.5 deg; after: 0.12 / 0.09 m and 0.32 / 0.26 deg
    assert result.optimized.tolist() == [False, True, True] and result.num_objects == 6
    assert result.shared_objects.tolist() == [6, 6, 6]
    assert np.all(xy_after[1:] < 0.2 * xy_before[1:]) and np.all(xy_after[1:] < 0.15)
    assert np.all(yaw_after[1:] < 0.25 * yaw_before[1:])
    np.testing.assert_array_equal(result.to_ego[0], shared[0])  # the ego is the fixed reference


def test_over_many_scenes_the_error_drops_to_the_detector_noise_level():
    before, after = [], []
    for seed in range(10):
        true, shared, obs = scene(seed)
        before.append(errors(shared, true)[0][1:])
        after.append(errors(solve_pose_graph(shared, obs).to_ego, true)[0][1:])
    assert np.mean(before) > 0.75 and np.mean(after) < 0.12 and np.max(after) < 0.3  # box noise: 0.1 m


def test_an_outlier_box_does_not_break_the_correction():
    true, shared, obs = scene()
    poses = obs[1].poses.copy()
    poses[0, :2] += [2.0, -1.5]  # a 2.5 m wrong box, still within match distance of the object
    obs[1] = AgentBoxes(poses=poses, variances=obs[1].variances)
    robust = solve_pose_graph(shared, obs)
    linear = solve_pose_graph(shared, obs, config=PoseGraphConfig(loss="linear"))
    xy_before = errors(shared, true)[0]
    xy_robust, xy_linear = errors(robust.to_ego, true)[0], errors(linear.to_ego, true)[0]
    assert robust.num_objects == 6 and np.all(xy_robust[1:] < 0.25 * xy_before[1:])
    assert xy_robust[1] < 0.5 * xy_linear[1]  # the Cauchy loss is what absorbs the outlier


def test_agent_with_too_few_shared_objects_keeps_its_shared_pose():
    true, shared, obs = scene(visible={2: [0, 1]})  # agent 2 sees 2 objects < min_shared_objects = 3
    result = solve_pose_graph(shared, obs)
    assert result.optimized.tolist() == [False, True, False]
    np.testing.assert_array_equal(result.to_ego[2], shared[2])
    assert result.shared_objects[2] == 0 and errors(result.to_ego, true)[0][1] < 0.15
    # no observations at all (no LiDAR): same
    result = solve_pose_graph(shared, [obs[0], obs[1], None])
    assert result.optimized.tolist() == [False, True, False]
    np.testing.assert_array_equal(result.to_ego[2], shared[2])
    # nothing in common with anybody: every pose unchanged
    result = solve_pose_graph(shared, [obs[0], None, None])
    assert not result.optimized.any() and np.array_equal(result.to_ego, shared)


def test_yaw_half_turn_flips_between_agents_change_nothing():
    true, shared, obs = scene()
    flipped = obs[2].poses.copy()
    flipped[[0, 2, 4], 2] += math.pi  # the detector's direction bin flipped on three boxes
    plain = solve_pose_graph(shared, obs)
    obs[2] = AgentBoxes(poses=flipped, variances=obs[2].variances)
    result = solve_pose_graph(shared, obs)
    np.testing.assert_allclose(result.to_ego, plain.to_ego, atol=1e-6)
    assert np.all(errors(result.to_ego, true)[1][1:] < 0.25 * np.abs(NOISE[1:, 2]))


def test_mutual_nearest_neighbours_do_not_chain_side_by_side_cars():
    # agent 0 sees two parked cars 2 m apart, agent 1 sees one box between them, nearer the second car
    xy = np.array([[0.0, 0.0], [0.0, 2.0], [0.0, 1.3], [10.0, 0.0], [10.2, 0.1]])
    agent = np.array([0, 0, 1, 0, 1])
    cluster = associate(xy, agent, max_distance=3.0)
    assert cluster[0] == -1  # a threshold alone would chain box 0 - box 2 - box 1 into one object
    assert cluster[1] == cluster[2] >= 0 and cluster[3] == cluster[4] >= 0 and cluster[1] != cluster[3]
    # beyond max_distance nothing is linked
    assert (associate(xy + np.array([[0, 0], [0, 0], [5, 0], [0, 0], [5, 0]]), agent, max_distance=3.0) == -1).all()


def test_matrix_with_se2_keeps_height_roll_and_pitch():
    rng = np.random.default_rng(3)
    from scipy.spatial.transform import Rotation

    t = np.tile(np.eye(4), (2, 1, 1))
    t[:, :3, :3] = Rotation.from_euler("ZYX", [[0.4, 0.05, -0.03], [-2.0, 0.02, 0.04]]).as_matrix()
    t[:, :3, 3] = rng.normal(size=(2, 3))
    xi = np.array([[1.0, 2.0, 0.9], [-3.0, 0.5, 3.0]])
    out = matrix_with_se2(t, xi)
    np.testing.assert_allclose(se2_from_matrix(out), xi, atol=1e-12)
    np.testing.assert_allclose(out[:, 2, 3], t[:, 2, 3])
    euler_in = Rotation.from_matrix(t[:, :3, :3]).as_euler("ZYX")
    euler_out = Rotation.from_matrix(out[:, :3, :3]).as_euler("ZYX")
    np.testing.assert_allclose(euler_out[:, 1:], euler_in[:, 1:], atol=1e-12)


def test_bad_inputs_are_refused():
    with pytest.raises(ValueError, match="loss"):
        PoseGraphConfig(loss="tukey")
    with pytest.raises(ValueError, match="variances"):
        AgentBoxes(poses=np.zeros((2, 3)), variances=np.zeros((2, 3)))
    with pytest.raises(ValueError, match="observation sets"):
        solve_pose_graph(np.tile(np.eye(4), (2, 1, 1)), [None])
