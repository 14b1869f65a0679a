"""A tiny simulator preset (small world, sparse LiDARs, two small cameras) shared by the sim tests."""

import pytest

from bm2cp.sim.config import load_sim_config

TINY = [
    "world.blocks_x=2", "world.blocks_y=2", "world.block_size_min=45.0", "world.block_size_max=55.0",
    "traffic.vehicles_per_100m=3.0", "traffic.warmup_steps=10",
    "lidar.channels=16", "lidar.azimuth_resolution=1.0", "lidar.max_range=60.0",
    "sparse_lidar.channels=8", "sparse_lidar.azimuth_resolution=1.0",
    "rsu_lidar.channels=16", "rsu_lidar.azimuth_resolution=1.0",
    "agents.min_cavs=2", "agents.max_cavs=3",
    "cameras=[{name: camera0, width: 120, height: 90, focal: 50.35, x: 2.5, z: 1.0},"
    " {name: camera3, width: 120, height: 90, focal: 50.35, x: -2.0, z: 1.5, yaw: 180.0}]",
    "rsu_cameras=[{name: camera0, width: 120, height: 90, focal: 50.35, pitch: 15.0}]",
]


def tiny_config(*extra: str):
    return load_sim_config("opv2v-lite", TINY + list(extra))


@pytest.fixture(scope="session")
def tiny_cfg():
    return tiny_config()


@pytest.fixture(scope="session")
def make_tiny_cfg():
    return tiny_config


@pytest.fixture(scope="session")
def tiny_frames(tiny_cfg):
    """Three consecutive frames of one tiny scenario (with roadside unit), scene and object images kept."""
    from bm2cp.sim.scenario import ScenarioSimulator, make_spec

    cfg = tiny_config("agents.rsu_prob=1.0")
    sim = ScenarioSimulator(cfg=cfg, spec=make_spec(3, "train", 0, 3), keep_scene=True)
    return sim, list(sim.frames())
