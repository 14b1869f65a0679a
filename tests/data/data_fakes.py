"""In-memory scenario frames and a tiny fake reader for the coopdata tests (no files, no FORMATS dependency)."""

from __future__ import annotations

import dataclasses

import numpy as np

from bm2cp.data.types import AgentFrame, CameraView, DatasetIndex, ScenarioFrame
from bm2cp.geometry.boxes import transform_boxes
from bm2cp.geometry.poses import pose_from_xyz_yaw, relative_transform

#: OpenCV camera axes (x right, y down, z forward) -> LiDAR axes (x forward, y left, z up), camera at the origin.
CAM_AXES_TO_LIDAR = np.array([[0.0, 0.0, 1.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0.0, -1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]])


def camera(name: str = "camera0", *, hw: tuple[int, int] = (60, 80), yaw: float = 0.0, seed: int = 0) -> CameraView:
    """A camera 1.5 m above the LiDAR looking along ``yaw``, with a random image and a GT depth map."""
    h, w = hw
    rng = np.random.default_rng(seed)
    k = np.array([[0.5 * w, 0.0, w / 2.0], [0.0, 0.5 * w, h / 2.0], [0.0, 0.0, 1.0]])
    mount = pose_from_xyz_yaw(0.5, 0.0, 0.3, yaw) @ CAM_AXES_TO_LIDAR
    return CameraView(name=name, image=rng.integers(0, 256, (h, w, 3), dtype=np.uint8), intrinsic=k,
                      cam_to_lidar=mount, depth=rng.uniform(1, 50, (h, w)).astype(np.float32))


def world_boxes(n: int = 12, seed: int = 0, spread: float = 60.0) -> tuple[np.ndarray, np.ndarray]:
    """(n, 7) world boxes on a ring of cars around the origin and their ids 100..."""
    rng = np.random.default_rng(seed)
    xy = rng.uniform(-spread, spread, (n, 2))
    boxes = np.column_stack([xy, np.full(n, 0.75), np.full(n, 4.0), np.full(n, 1.8), np.full(n, 1.5),
                             rng.uniform(-np.pi, np.pi, n)])
    return boxes, np.arange(100, 100 + n, dtype=np.int64)


def agent(agent_id: int, x: float, y: float, yaw: float = 0.0, *, world: tuple[np.ndarray, np.ndarray] | None = None,
          n_points: int = 200, n_cameras: int = 1, sees: float = 80.0, infra: bool = False, seed: int = 0,
          cam_hw: tuple[int, int] = (60, 80)) -> AgentFrame:
    """An agent at world (x, y, 1.8) listing the world boxes within ``sees`` metres (its own box excluded)."""
    pose = pose_from_xyz_yaw(x, y, 1.8, yaw)
    rng = np.random.default_rng(seed + 1000 + agent_id)
    points = None if n_points < 0 else np.column_stack(
        [rng.uniform(-30, 30, (n_points, 3)), rng.uniform(0, 1, n_points)]).astype(np.float32)
    cams = [camera(f"camera{i}", hw=cam_hw, yaw=i * np.pi / 2, seed=seed + i) for i in range(n_cameras)] or None
    boxes, ids = (np.zeros((0, 7)), np.zeros((0,), np.int64)) if world is None else world
    if len(boxes):
        near = np.linalg.norm(boxes[:, :2] - [x, y], axis=1) <= sees
        boxes = transform_boxes(boxes[near], relative_transform(np.eye(4), pose))
        ids = ids[near]
    return AgentFrame(agent_id=agent_id, lidar_pose=pose, points=points, cameras=cams, boxes=boxes, box_ids=ids,
                      box_classes=["Car"] * len(ids), is_infrastructure=infra)


def frame(agents: list[AgentFrame], *, scenario: str = "s0", timestamp: int = 0, split: str = "train") -> ScenarioFrame:
    return ScenarioFrame(scenario=scenario, timestamp=timestamp, agents={a.agent_id: a for a in agents}, split=split)


def moving_scenario(n_frames: int = 4, *, scenario: str = "s0", split: str = "train",
                    n_cameras: int = 1) -> list[ScenarioFrame]:
    """Three agents driving along +x at 1 m per frame; the frame number is encoded in each agent's points."""
    world = world_boxes(seed=3)
    out = []
    for t in range(n_frames):
        agents = [agent(0, 0.0 + t, 0.0, world=world, n_cameras=n_cameras, seed=t),
                  agent(1, 10.0 + t, 5.0, 0.3, world=world, n_cameras=n_cameras, seed=t),
                  agent(2, -15.0 + t, -4.0, -0.2, world=world, n_cameras=0, seed=t)]
        for a in agents:
            a.points[:, 3] = t / 10.0  # which frame the data came from
        out.append(frame(agents, scenario=scenario, timestamp=10 + t, split=split))
    return out


class FakeReader:
    """A reader over in-memory frames with the FORMATS reader interface (``index()``, ``load(...)``)."""

    def __init__(self, frames: list[ScenarioFrame], *, fail_at: tuple[str, int] | None = None) -> None:
        self.frames = {(f.split, f.scenario, f.timestamp): f for f in frames}
        self.fail_at = fail_at
        self.loads: list[tuple[str, int]] = []

    def index(self) -> DatasetIndex:
        ts: dict[str, dict[str, list[int]]] = {}
        agents: dict[str, list[int]] = {}
        for (split, scen, t), f in sorted(self.frames.items()):
            ts.setdefault(split, {}).setdefault(scen, []).append(t)
            agents[scen] = sorted(set(agents.get(scen, [])) | set(f.agents))
        return DatasetIndex(root="/fake", format="fake", timestamps=ts, agents=agents)

    def load(self, split: str, scenario: str, timestamp: int, *, load_points: bool = True,
             load_images: bool = True) -> ScenarioFrame:
        self.loads.append((scenario, timestamp))
        if self.fail_at == (scenario, timestamp):
            raise ValueError("corrupt point cloud")
        f = self.frames[(split, scenario, timestamp)]
        agents = {i: dataclasses.replace(a, points=a.points if load_points else None,
                                         cameras=a.cameras if load_images else None) for i, a in f.agents.items()}
        return dataclasses.replace(f, agents=agents)
