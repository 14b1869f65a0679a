"""World and scenario invariants: persistent ids, consistent GT across agents and time, reproducibility."""

import numpy as np

from bm2cp.geometry.boxes import transform_boxes
from bm2cp.sim.config import load_sim_config
from bm2cp.sim.scenario import ScenarioSimulator, make_spec
from bm2cp.sim.traffic import Traffic
from bm2cp.sim.world import build_world


def _world_boxes(agent):
    return dict(zip(agent.box_ids.tolist(), transform_boxes(agent.boxes, agent.lidar_pose)))


def test_ids_consistent_across_agents_and_time(tiny_frames):
    sim, frames = tiny_frames
    dt = sim.cfg.traffic.dt
    previous = None
    for sf in frames:
        truth_boxes = dict(zip(sf.truth.ids.tolist(), sf.truth.boxes_world))
        merged = {}
        for agent in sf.frame.agents.values():
            assert len(agent.box_ids) == len(set(agent.box_ids.tolist())) == len(agent.box_classes)
            assert agent.agent_id not in agent.box_ids.tolist() or agent.is_infrastructure
            for vid, box in _world_boxes(agent).items():
                # Every agent places the same vehicle at the same world box (the simulator's truth).
                np.testing.assert_allclose(box[:6], truth_boxes[vid][:6], atol=1e-6)
                assert abs(np.sin(box[6] - truth_boxes[vid][6])) < 1e-6
                merged[vid] = box
        if previous is not None:
            for vid in set(previous) & set(truth_boxes):
                a, b = previous[vid], truth_boxes[vid]
                np.testing.assert_allclose(a[3:6], b[3:6])  # sizes persist
                assert np.linalg.norm(a[:2] - b[:2]) <= 20.0 * dt + 1e-6  # at most 72 km/h between frames
        previous = truth_boxes
        assert len(merged) > 0


def test_collaborators_add_vehicles_and_rsu_ids_are_negative(tiny_frames):
    _, frames = tiny_frames
    sf = frames[0]
    ids = list(sf.frame.agents)
    rsu = [a for a in sf.frame.agents.values() if a.is_infrastructure]
    assert len(rsu) == 1 and rsu[0].agent_id < 0 and ids[-1] == rsu[0].agent_id
    cav = [a for a in sf.frame.agents.values() if not a.is_infrastructure]
    assert 2 <= len(cav) <= 3
    ego = set(sf.frame.ego.box_ids.tolist())
    union = set().union(*(set(a.box_ids.tolist()) for a in sf.frame.agents.values()))
    assert ego < union  # occlusion is real: others see vehicles the ego does not
    # The CAVs stay within the configured distance of the ego at the start.
    ego_xy = sf.frame.ego.lidar_pose[:2, 3]
    for a in cav[1:]:
        assert np.linalg.norm(a.lidar_pose[:2, 3] - ego_xy) < 50.0 + 1.0


def test_same_seed_same_data_and_splits_differ(make_tiny_cfg):
    cfg = make_tiny_cfg()
    spec = make_spec(7, "train", 1, 1)
    a = next(ScenarioSimulator(cfg=cfg, spec=spec).frames()).frame
    b = next(ScenarioSimulator(cfg=cfg, spec=spec).frames()).frame
    assert a.scenario == b.scenario and list(a.agents) == list(b.agents)
    for aid in a.agents:
        np.testing.assert_array_equal(a.agents[aid].points, b.agents[aid].points)
        np.testing.assert_array_equal(a.agents[aid].cameras[0].image, b.agents[aid].cameras[0].image)
        np.testing.assert_array_equal(a.agents[aid].boxes, b.agents[aid].boxes)
    other = make_spec(7, "test", 1, 1)
    assert other.seed != spec.seed and other.name != spec.name
    assert len({make_spec(7, s, i, 1).seed for s in ("train", "validate", "test") for i in range(50)}) == 150
    assert len({make_spec(7, "train", i, 1).name for i in range(50)}) == 50


def test_traffic_keeps_distance(make_tiny_cfg):
    cfg = make_tiny_cfg()
    rng = np.random.default_rng(5)
    world = build_world(cfg=cfg.world, traffic=cfg.traffic, rng=rng)
    traffic = Traffic(world=world, cfg=cfg.traffic, rng=rng)
    start = traffic.snapshot().poses[:, :2, 3].copy()
    for _ in range(60):
        traffic.step()
    snap = traffic.snapshot()
    moved = np.linalg.norm(snap.poses[:, :2, 3] - start, axis=1)
    assert np.median(moved[snap.moving]) > 5.0 and np.all(moved[~snap.moving] == 0)
    boxes = snap.boxes_world()
    d = np.linalg.norm(boxes[:, None, :2] - boxes[None, :, :2], axis=-1)
    np.fill_diagonal(d, np.inf)
    # Centres never closer than half the sum of the two widths (no interpenetration side by side or in queues).
    min_gap = (boxes[:, None, 4] + boxes[None, :, 4]) / 2
    assert np.mean(d < min_gap) < 0.002


def test_presets_load_with_their_sensor_settings():
    full = load_sim_config("opv2v")
    assert full.lidar.channels == 64 and len(full.cameras) == 4
    assert (full.cameras[0].width, full.cameras[0].height, full.cameras[0].focal) == (800, 600, 335.64)
    lite = load_sim_config("opv2v-lite")
    assert lite.lidar.channels == 32 and lite.cameras[0].width == 256
    # Same horizontal field of view as the full rig.
    assert abs(lite.cameras[0].width / lite.cameras[0].focal - 800 / 335.64) < 1e-3
    dair = load_sim_config("dair")
    assert dair.format == "dair" and (dair.cameras[0].width, dair.cameras[0].height) == (1920, 1080)
    assert load_sim_config("opv2v-lite", ["lidar.channels=16"]).lidar.channels == 16


def test_stats_collect_counts_consistently(make_tiny_cfg):
    from bm2cp.sim.stats import collect

    st = collect(make_tiny_cfg(), seed=4, scenarios=1, frames=2, min_pixels=10)
    assert st.frames == 2 and st.in_range > 0
    assert st.seen_ego <= st.seen_any <= st.in_range
    assert np.all(st.hit_vehicles <= st.vehicles) and st.points_sum.sum() > 0
    assert st.camera_visible_sparse <= st.camera_visible
    assert "by some agent" in st.report()
