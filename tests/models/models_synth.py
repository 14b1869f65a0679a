"""Tiny seeded collaborative scenes for the model tests: cars as boxes, points sampled on their surfaces and
on the ground, several agents each seeing the scene from its own pose (used by the tests and conftest.py)."""

from __future__ import annotations

import copy
import math

import numpy as np
import torch

from bm2cp.data.sample import Batch
from bm2cp.geometry.poses import pose_from_xyz_yaw

GROUND_Z = -1.78

#: Overrides of the lite preset that keep the tests fast: a 64 x 32 m range (80 x 40 cells) and thin layers.
TINY = {
    "grid": {"pc_range": [-32.0, -16.0, -3.0, 32.0, 16.0, 1.0]},
    "pillars": {"channels": 16},
    "backbone": {"layers": [1, 1, 1], "filters": [16, 32, 64], "upsample_filters": [16, 16, 16]},
}

#: A smaller range (38.4 x 19.2 m, 48 x 24 cells) with the same thin layers, for the overfit tests.
SMALL = {**copy.deepcopy(TINY), "grid": {"pc_range": [-19.2, -9.6, -3.0, 19.2, 9.6, 1.0]}}


def random_boxes(rng: np.random.Generator, n: int, *, margin: float = 4.0, extent=(26.0, 12.0)) -> np.ndarray:
    """(n, 7) non-overlapping car boxes inside ``[-extent, extent]`` (ego frame)."""
    boxes: list[np.ndarray] = []
    while len(boxes) < n:
        x, y = rng.uniform(-extent[0], extent[0]), rng.uniform(-extent[1], extent[1])
        if any(np.hypot(x - b[0], y - b[1]) < margin + 2 for b in boxes):
            continue
        l, w, h = rng.uniform(3.6, 4.4), rng.uniform(1.6, 1.9), rng.uniform(1.4, 1.7)
        boxes.append(np.array([x, y, GROUND_Z + h / 2, l, w, h, rng.uniform(-math.pi, math.pi)]))
    return np.stack(boxes) if boxes else np.zeros((0, 7))


def surface_points(rng: np.random.Generator, boxes: np.ndarray, per_box: int) -> np.ndarray:
    """(n * per_box, 3) points uniformly on the 4 sides and the top of each box (world = ego frame)."""
    out = []
    for x, y, z, l, w, h, yaw in boxes:
        face = rng.integers(0, 5, per_box)
        a, b = rng.uniform(-0.5, 0.5, per_box), rng.uniform(-0.5, 0.5, per_box)
        fx = np.select([face == 0, face == 1], [np.full(per_box, 0.5), np.full(per_box, -0.5)], a)
        fy = np.select([face == 2, face == 3], [np.full(per_box, 0.5), np.full(per_box, -0.5)], np.where(face < 2, a, b))
        fz = np.where(face == 4, 0.5, b)
        local = np.stack([fx * l, fy * w, fz * h], 1)
        c, s = math.cos(yaw), math.sin(yaw)
        out.append(local @ np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]]) + np.array([x, y, z]))
    return np.concatenate(out) if out else np.zeros((0, 3))


def make_sample(
    rng: np.random.Generator, *, num_agents: int, num_boxes: int, empty_agents: tuple[int, ...] = (),
    no_lidar_agents: tuple[int, ...] = (), per_box: int = 150, ground: int = 1500, extent=(26.0, 12.0),
) -> tuple[list[torch.Tensor | None], torch.Tensor, torch.Tensor]:
    """Points of every agent (own frames), (A, 4, 4) agent -> ego transforms and (M, 7) ego-frame GT."""
    boxes = random_boxes(rng, num_boxes, extent=extent)
    world = np.concatenate(
        [
            surface_points(rng, boxes, per_box),
            np.stack([rng.uniform(-40, 40, ground), rng.uniform(-20, 20, ground), np.full(ground, GROUND_Z)], 1),
        ]
    )
    points, to_ego = [], []
    for a in range(num_agents):
        t = np.eye(4) if a == 0 else pose_from_xyz_yaw(rng.uniform(-8, 8), rng.uniform(-4, 4), 0.0, rng.uniform(-1, 1))
        to_ego.append(t)
        if a in no_lidar_agents:
            points.append(None)
            continue
        if a in empty_agents:
            points.append(torch.zeros((0, 4)))
            continue
        local = (world - t[:3, 3]) @ t[:3, :3]  # inv(t) applied to the ego-frame points
        keep = rng.uniform(size=len(local)) < 0.8
        p = np.concatenate([local[keep], rng.uniform(0, 1, (int(keep.sum()), 1))], 1).astype(np.float32)
        points.append(torch.from_numpy(p))
    return points, torch.tensor(np.stack(to_ego), dtype=torch.float32), torch.tensor(boxes, dtype=torch.float32)


def make_batch(samples: list[tuple[list, torch.Tensor, torch.Tensor]]) -> Batch:
    points = [p for s in samples for p in s[0]]
    return Batch(
        record_len=torch.tensor([len(s[0]) for s in samples]),
        to_ego=torch.cat([s[1] for s in samples]),
        points=points,
        cameras=None,
        has_lidar=torch.tensor([p is not None for p in points]),
        has_camera=torch.zeros(len(points), dtype=torch.bool),
        gt_boxes=[s[2] for s in samples],
    )


def agents_batch(agents: int, *, extent=(26.0, 12.0)) -> Batch:
    """The forward / backward tests' batch (seeded by ``agents``): a sample of ``agents`` agents around 3 cars,
    then a sample of the ego alone around 2 (a second sample with no collaborator)."""
    rng = np.random.default_rng(agents)
    return make_batch([make_sample(rng, num_agents=agents, num_boxes=3, extent=extent),
                       make_sample(rng, num_agents=1, num_boxes=2, extent=extent)])


def overfit_frames(*, frames: int = 3, agents: int = 2, boxes: int = 3, extent=(15.0, 6.5), seed: int = 1) -> Batch:
    """The overfit tests' batch: ``frames`` samples of ``agents`` agents around ``boxes`` cars in ``extent``."""
    rng = np.random.default_rng(seed)
    return make_batch([make_sample(rng, num_agents=agents, num_boxes=boxes, extent=extent) for _ in range(frames)])


def fusion_inputs(record_len: list[int], *, channels: int = 6, height: int, width: int, seed: int = 0):
    """Seeded fusion inputs: (A_tot, C, H, W) float64 maps, an (A_tot, 1, H, W) float64 {0, 1} mask (60 % ones)
    and the (B,) record_len tensor."""
    g = torch.Generator().manual_seed(seed)
    a = int(sum(record_len))
    x = torch.randn(a, channels, height, width, generator=g, dtype=torch.float64)
    m = (torch.rand(a, 1, height, width, generator=g) > 0.4).double()
    return x, m, torch.tensor(record_len)


def add_front_cameras(batch: Batch, *, height: int = 32, width: int = 48, seed: int = 0) -> Batch:
    """``batch`` with one random-image front camera per agent, 1.5 m above its LiDAR (in place; returned)."""
    from bm2cp.data.sample import CameraBatch

    a = len(batch.points)
    k = torch.tensor([[24.0, 0.0, (width - 1) / 2], [0.0, 24.0, (height - 1) / 2], [0.0, 0.0, 1.0]])
    c2l = torch.eye(4).repeat(a, 1, 1, 1)
    c2l[:, 0, :3, :3] = torch.tensor([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])  # OpenCV -> LiDAR axes
    c2l[:, 0, 2, 3] = 1.5
    images = torch.randn(a, 1, 3, height, width, generator=torch.Generator().manual_seed(seed))
    batch.cameras = CameraBatch(images=images, intrinsics=k.expand(a, 1, 3, 3).clone(), cam_to_lidar=c2l,
                                valid=torch.ones(a, 1, dtype=torch.bool))
    batch.has_camera = torch.ones(a, dtype=torch.bool)
    return batch


def packaged_experiment(name: str, method: str):
    """The packaged experiment ``name`` of ``method``, checked to share the attention experiment's schedule and
    data (the baselines of one table train alike)."""
    from bm2cp.commands.train import resolve_config
    from bm2cp.engine.experiment import load_experiment

    cfg = load_experiment(resolve_config(name))
    baseline = load_experiment(resolve_config(name.replace(method, "attention")))
    assert cfg.optim == baseline.optim and cfg.data == baseline.data
    return cfg
