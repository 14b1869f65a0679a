import dataclasses

import numpy as np
import pytest
from data_fakes import agent, frame, world_boxes

from bm2cp.config import config_from_dict
from bm2cp.data.cooperative import CooperativeConfig, CooperativeSampleBuilder, noisy_pose
from bm2cp.errors import ConfigError
from bm2cp.geometry.boxes import transform_boxes
from bm2cp.geometry.poses import relative_transform


def builder(**kw) -> CooperativeSampleBuilder:
    return CooperativeSampleBuilder(config=CooperativeConfig(**kw))


def test_comm_range_uses_2d_distance_and_max_agents_keeps_nearest():
    a = [agent(0, 0, 0), agent(1, 69.9, 0), agent(2, 0, 70.1), agent(3, 10, 0)]
    a[1].lidar_pose[2, 3] = 30.0  # height does not count
    s = builder(max_agents=5).build(frame(a))
    assert [x.agent_id for x in s.agents] == [0, 3, 1]  # ego, then nearest first; 70.1 m is out

    many = [agent(0, 0, 0)] + [agent(i, 5.0 * (7 - i), 1.0) for i in range(1, 7)]  # agent 6 nearest
    s = builder(max_agents=3).build(frame(many))
    assert [x.agent_id for x in s.agents] == [0, 6, 5]
    assert s.to_ego.shape == s.to_ego_clean.shape == (3, 4, 4)
    assert builder(max_agents=1).build(frame(many)).num_agents == 1


def test_to_ego_maps_collaborator_frame_into_ego_frame():
    a = [agent(0, 3, 2, 0.4), agent(1, 20, -5, -1.1)]
    s = builder().build(frame(a))
    p_world = np.array([25.0, 1.0, 0.5, 1.0])
    p_collab = np.linalg.inv(a[1].lidar_pose) @ p_world
    np.testing.assert_allclose(s.to_ego[1] @ p_collab, np.linalg.inv(a[0].lidar_pose) @ p_world, atol=1e-9)
    np.testing.assert_allclose(s.to_ego[0], np.eye(4))
    np.testing.assert_array_equal(s.to_ego, s.to_ego_clean)  # no noise configured


def test_gt_merged_by_id_in_ego_frame_with_collaborator_vehicle_and_range_filter():
    world, ids = world_boxes(n=30, seed=1, spread=70.0)
    ego = agent(0, 0, 0, 0.2, world=(world, ids), sees=35.0)
    collab = agent(1, 30, 10, -0.5, world=(world, ids), sees=35.0)
    far = agent(2, 200, 0, world=(world, ids), sees=500.0)  # out of comm range: its boxes do not count
    # The ego lists the collaborator's own car (id 7); the collaborator never lists itself.
    collab_car = np.array([[30.0, 10.0, 0.75, 4.5, 1.9, 1.6, -0.5]])
    ego.boxes = np.concatenate([ego.boxes, transform_boxes(collab_car, relative_transform(np.eye(4), ego.lidar_pose))])
    ego.box_ids = np.concatenate([ego.box_ids, [7]])
    s = builder(pc_range=(-60, -40, -3, 60, 40, 1)).build(frame([ego, collab, far]))

    listed = set(ego.box_ids) | set(collab.box_ids)
    assert set(s.gt_ids) <= listed and 7 in set(s.gt_ids)
    assert len(set(s.gt_ids)) == len(s.gt_ids)  # deduplicated
    all_world = np.concatenate([world, collab_car])
    all_ids = np.concatenate([ids, [7]])
    expected = transform_boxes(all_world, relative_transform(np.eye(4), ego.lidar_pose))
    for box, i in zip(s.gt_boxes, s.gt_ids):
        np.testing.assert_allclose(box[:6], expected[all_ids == i][0][:6], atol=1e-9)
    # Every listed box whose 8 corners are in range is kept, and only those.
    from bm2cp.geometry.boxes import boxes_to_corners
    corners = boxes_to_corners(expected)
    inside = ((corners >= [-60, -40, -3]) & (corners <= [60, 40, 1])).all(axis=(1, 2))
    want = {int(i) for i, k in zip(all_ids, inside) if k and i in listed}
    assert set(s.gt_ids.tolist()) == want and len(want) > 3


def test_range_filter_needs_all_corners():
    e = agent(0, 0, 0)
    e.boxes = np.array([[49.0, 0, -1.0, 4.0, 1.8, 1.5, 0.0],   # corners reach x = 51 -> kept
                        [50.0, 0, -1.0, 4.0, 1.8, 1.5, 0.0],   # centre inside, a corner at 52 -> dropped
                        [0.0, 0, -2.5, 4.0, 1.8, 1.5, 0.0]])   # bottom at z = -3.25 -> dropped
    e.box_ids = np.array([1, 2, 3])
    s = builder().build(frame([e]))
    assert s.gt_ids.tolist() == [1]
    assert s.gt_boxes.shape == (1, 7) and s.gt_boxes.dtype == np.float64


def test_agent_without_points_or_gt():
    a = [agent(0, 0, 0, n_points=0), agent(1, 10, 0, n_points=-1)]  # empty cloud vs no LiDAR
    s = builder().build(frame(a))
    assert s.agents[0].points.shape == (0, 4)
    assert s.agents[1].points is None and s.agents[1].has_camera
    assert s.gt_boxes.shape == (0, 7) and s.gt_ids.shape == (0,) and s.gt_ids.dtype == np.int64


def test_noise_fresh_per_agent_and_frame_and_gt_clean():
    world = world_boxes(seed=2)
    a = [agent(0, 0, 0, world=world), agent(1, 12, 3, 0.3, world=world), agent(2, -8, 9, 2.0, world=world)]
    clean = builder().build(frame(a, timestamp=5))
    b = builder(noise_xy_std=0.4, noise_yaw_std=0.4, noise_seed=3)
    s = b.build(frame(a, timestamp=5))
    np.testing.assert_array_equal(s.gt_boxes, clean.gt_boxes)
    np.testing.assert_array_equal(s.gt_ids, clean.gt_ids)
    np.testing.assert_array_equal(s.to_ego_clean, clean.to_ego)
    np.testing.assert_array_equal(s.to_ego[0], np.eye(4))  # the ego is the reference
    # The shared pose is the clean pose with the drawn (dx, dy, dyaw).
    for k in (1, 2):
        shared = a[0].lidar_pose @ s.to_ego[k]
        aid = s.agents[k].agent_id
        np.testing.assert_allclose(shared, noisy_pose(s.agents[k].lidar_pose, *b.pose_noise("s0", 5, aid)), atol=1e-9)
    n1, n2 = b.pose_noise("s0", 5, 1), b.pose_noise("s0", 5, 2)
    assert n1 != n2 and n1 != b.pose_noise("s0", 6, 1) and n1 != b.pose_noise("s1", 5, 1)
    assert n1 != b.pose_noise("s0", 5, 1, epoch=1)
    assert n1 == builder(noise_xy_std=0.4, noise_yaw_std=0.4, noise_seed=3).pose_noise("s0", 5, 1)  # seeded
    # An agent's noise does not depend on which other agents are present.
    s2 = b.build(frame([a[0], a[2]], timestamp=5))
    k2 = [x.agent_id for x in s.agents].index(2)
    np.testing.assert_allclose(s2.to_ego[1], s.to_ego[k2])
    assert not np.allclose(s.to_ego[k2], s.to_ego_clean[k2])
    # Gaussian with the configured std (x, y in m; yaw in degrees).
    draws = np.array([b.pose_noise("s0", t, 1) for t in range(2000)])
    np.testing.assert_allclose(draws.std(axis=0), [0.4, 0.4, np.radians(0.4)], rtol=0.08)
    assert abs(draws[:, 0].mean()) < 0.04 and abs(np.corrcoef(draws[:, 0], draws[:, 1])[0, 1]) < 0.08


def test_time_delay_takes_collaborator_data_from_earlier_frame():
    world = world_boxes(seed=4)
    now = frame([agent(0, 5, 0, world=world), agent(1, 25, 0, world=world)], timestamp=12)
    then = frame([agent(0, 3, 0, world=world), agent(1, 22, 1, world=world), agent(9, 0, 5)], timestamp=10)
    for a in then.agents.values():
        a.points[:, 3] = 0.9
    b = builder(time_delay=2)
    s = b.build(now, delayed_frame=then)
    assert s.time_delay == 2 and [a.agent_id for a in s.agents] == [0, 1]  # agent 9 was never in range now
    assert np.all(s.agents[0].points[:, 3] != 0.9) and np.all(s.agents[1].points[:, 3] == 0.9)
    np.testing.assert_allclose(s.to_ego_clean[1], relative_transform(then.agents[1].lidar_pose,
                                                                     now.agents[0].lidar_pose))
    np.testing.assert_array_equal(s.gt_boxes, builder().build(now).gt_boxes)  # GT is of the present
    with pytest.raises(ValueError, match="delayed frame"):
        b.build(now)
    gone = frame([agent(0, 3, 0)], timestamp=10)  # collaborator absent in the earlier frame -> dropped
    assert b.build(now, delayed_frame=gone, applied_delay=2).num_agents == 1


def test_ego_choice_fixed_given_and_random_in_training():
    a = [agent(4, 0, 0), agent(2, 10, 0), agent(-1, 5, 5, infra=True), agent(8, -10, 0)]
    f = frame(a)
    assert builder().build(f).ego_id == 4
    s = builder(ego_id=2).build(f)
    assert s.ego_id == 2 and s.agents[0].agent_id == 2
    np.testing.assert_allclose(s.to_ego[0], np.eye(4))
    with pytest.raises(ValueError, match="ego id 5"):
        builder(ego_id=5).build(f)
    b = builder()
    picks = {b.choose_ego(f, rng=np.random.default_rng(i)) for i in range(60)}
    assert picks == {4, 2, 8}  # vehicles only, every one reachable
    assert builder(random_ego_in_training=False).choose_ego(f, rng=np.random.default_rng(0)) == 4


def test_config_validation_and_yaml():
    cfg = config_from_dict(CooperativeConfig, {"comm_range": 50, "pc_range": [-10, -10, -3, 10, 10, 1],
                                               "sensors": "ego=lidar"})
    assert cfg.comm_range == 50.0 and cfg.pc_range == (-10.0, -10.0, -3.0, 10.0, 10.0, 1.0)
    assert CooperativeConfig().pc_range == (-51.2, -25.6, -3.0, 51.2, 25.6, 1.0)
    for bad in ({"max_agents": 0}, {"comm_range": -1.0}, {"pc_range": [0, 0, 0, -1, 1, 1]},
                {"noise_xy_std": -0.1}, {"time_delay": -1}, {"sensors": "ego=radar"}):
        with pytest.raises(ConfigError):
            config_from_dict(CooperativeConfig, bad, "cfg.yaml")
    with pytest.raises(ConfigError, match="cfg.yaml"):
        config_from_dict(CooperativeConfig, {"sensors": "ego=radar"}, "cfg.yaml")
    assert dataclasses.replace(cfg, sensors="").sensors == ""


def test_max_cameras_keeps_the_first_cameras_of_every_agent():
    a = [agent(0, 0, 0, n_cameras=4), agent(1, 10, 0, n_cameras=3), agent(2, -10, 0, n_cameras=0)]
    s = builder(max_cameras=2).build(frame(a))
    assert [None if x.cameras is None else [c.name for c in x.cameras] for x in s.agents] == [
        ["camera0", "camera1"], ["camera0", "camera1"], None]
    assert [len(x.cameras) for x in builder().build(frame(a)).agents[:2]] == [4, 3]
    with pytest.raises(ConfigError, match="max_cameras"):
        CooperativeConfig(max_cameras=0)
