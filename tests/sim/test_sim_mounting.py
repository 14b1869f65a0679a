"""Sensor mounting on the carrier (LiDAR above every agent class's roof, roof-rack cameras) and the per-CAV
choice of the sparse LiDAR."""

import dataclasses

import numpy as np
import pytest

from bm2cp.sim.agents import AgentSpec, assign_lidars
from bm2cp.sim.config import CameraConfig
from bm2cp.sim.lidar import scan
from bm2cp.sim.scenario import ScenarioSimulator, make_spec
from bm2cp.sim.scene import FrameScene
from bm2cp.sim.traffic import VehicleSnapshot
from bm2cp.sim.vehicles import build_vehicle
from bm2cp.sim.world import build_world

KINDS = ("car", "suv", "van", "truck", "bus")


def _lone_vehicle(kind: str, seed: int, world) -> tuple[VehicleSnapshot, AgentSpec]:
    model = build_vehicle(kind, np.random.default_rng(seed), object_id=1000)
    pose = np.eye(4)
    pose[:2, 3] = world.roads.node_xy[0]  # an intersection: open road all around
    snap = VehicleSnapshot(ids=np.array([1000]), models=[model], poses=pose[None], speeds=np.zeros(1),
                           moving=np.ones(1, bool))
    return snap, model


def _near_ground_returns(cfg, world, kind: str, seed: int) -> int:
    """Ground returns within 13 m of a lone vehicle's LiDAR (no random dropout)."""
    snap, model = _lone_vehicle(kind, seed, world)
    spec = AgentSpec(agent_id=1000, is_infrastructure=False, lidar=cfg.lidar, cameras=[], vehicle_id=1000)
    carrier, body = spec.body(snap)
    pose = spec.lidar_pose(carrier, body)
    scene = FrameScene(static=world.mesh, vehicles=snap)
    sweep = scan(scene=scene, world=world, cfg=dataclasses.replace(cfg.lidar, dropoff_general_rate=0.0),
                 lidar_pose=pose, body=body, rng=np.random.default_rng(1))
    assert not (sweep.object_id == 1000).any()  # the own body is still never returned
    world_pts = sweep.points[:, :3].astype(np.float64) @ pose[:3, :3].T + pose[:3, 3]
    return int(((world_pts[:, 2] < 0.3) & (np.linalg.norm(sweep.points[:, :2], axis=1) < 13.0)).sum())


@pytest.mark.parametrize("kind", KINDS)
def test_lidar_sits_above_the_roof_of_every_class(make_tiny_cfg, kind):
    cfg = make_tiny_cfg()
    world = build_world(cfg=cfg.world, traffic=cfg.traffic, rng=np.random.default_rng(0))
    for seed in range(3):
        snap, model = _lone_vehicle(kind, seed, world)
        spec = AgentSpec(agent_id=1000, is_infrastructure=False, lidar=cfg.lidar, cameras=[], vehicle_id=1000)
        carrier, body = spec.body(snap)
        pose = spec.lidar_pose(carrier, body)
        assert pose[2, 3] == pytest.approx(model.size[2] + cfg.lidar.roof_clearance)
        np.testing.assert_allclose(pose[:2, 3], carrier[:2, 3] + [cfg.lidar.mount_x, cfg.lidar.mount_y])


def test_tall_agents_see_the_ground_near_them(make_tiny_cfg):
    """The tallest SUV (an agent class) gets at least half the near-ground returns of the lowest car; with a fixed
    1.9 m mount its roof (up to 1.85 m) hid the ground (0 returns within 13 m measured on opv2v-lite)."""
    cfg = make_tiny_cfg("lidar.azimuth_resolution=2.0")
    world = build_world(cfg=cfg.world, traffic=cfg.traffic, rng=np.random.default_rng(0))
    heights = {k: [build_vehicle(k, np.random.default_rng(s), 0).size[2] for s in range(8)] for k in ("car", "suv")}
    car = _near_ground_returns(cfg, world, "car", int(np.argmin(heights["car"])))
    suv = _near_ground_returns(cfg, world, "suv", int(np.argmax(heights["suv"])))
    assert car > 100
    assert suv >= 0.5 * car, (car, suv)


def test_roof_rack_cameras_follow_the_roof(make_tiny_cfg):
    cfg = make_tiny_cfg()
    world = build_world(cfg=cfg.world, traffic=cfg.traffic, rng=np.random.default_rng(0))
    cams = [CameraConfig(name="front", x=2.5, z=1.0), CameraConfig(name="side", y=0.3, z=0.32, above_roof=True)]
    for kind in ("car", "bus"):
        snap, model = _lone_vehicle(kind, 0, world)
        spec = AgentSpec(agent_id=1000, is_infrastructure=False, lidar=cfg.lidar, cameras=cams, vehicle_id=1000)
        carrier, body = spec.body(snap)
        front, side = spec.camera_poses(carrier, body)
        assert front[2, 3] == pytest.approx(1.0)
        assert side[2, 3] == pytest.approx(model.size[2] + 0.32)


def test_rsu_cameras_cannot_be_roof_mounted(make_tiny_cfg):
    with pytest.raises(Exception, match="above_roof"):
        make_tiny_cfg("rsu_cameras=[{name: camera0, width: 120, height: 90, focal: 50.35, above_roof: true}]")


def test_sparse_lidar_needs_a_config(make_tiny_cfg):
    with pytest.raises(Exception, match="sparse_lidar"):
        make_tiny_cfg("agents.sparse_lidar_prob=0.5", "sparse_lidar=null")


def test_sparse_lidar_is_drawn_per_cav_and_moves_nothing_else(make_tiny_cfg):
    """prob 0: every CAV keeps the main LiDAR; prob 1: every CAV has the sparse one and the RSU keeps its own; the
    world, traffic and agents are the same either way (the choice has its own seed stream)."""
    sims = {}
    for p in (0.0, 1.0):
        cfg = make_tiny_cfg("agents.rsu_prob=1.0", f"agents.sparse_lidar_prob={p}")
        sims[p] = ScenarioSimulator(cfg=cfg, spec=make_spec(3, "train", 0, 1))
    dense, sparse = sims[0.0], sims[1.0]
    assert [a.agent_id for a in dense.agents] == [a.agent_id for a in sparse.agents]
    np.testing.assert_array_equal(dense.traffic.snapshot().poses, sparse.traffic.snapshot().poses)
    np.testing.assert_array_equal(dense.sun, sparse.sun)
    assert any(a.is_infrastructure for a in sparse.agents)
    for d, s in zip(dense.agents, sparse.agents):
        if d.is_infrastructure:
            assert d.lidar == s.lidar == sparse.cfg.rsu_lidar
        else:
            assert d.lidar == dense.cfg.lidar and s.lidar == sparse.cfg.sparse_lidar


def test_assign_lidars_draws_once_per_cav(make_tiny_cfg):
    cfg = make_tiny_cfg("agents.sparse_lidar_prob=0.5")
    specs = [AgentSpec(agent_id=k, is_infrastructure=False, lidar=cfg.lidar, cameras=[], vehicle_id=k)
             for k in range(400)]
    rng = np.random.default_rng(5)
    assign_lidars(specs, cfg=cfg, rng=rng)
    share = np.mean([s.lidar == cfg.sparse_lidar for s in specs])
    assert 0.4 < share < 0.6
    ref = np.random.default_rng(5)
    ref.random(400)
    assert rng.random() == ref.random()  # exactly one draw per CAV
