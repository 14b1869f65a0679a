"""Choosing the agents of a scenario: 2-5 connected vehicles driving near each other, plus roadside units
(RSUs) on intersection corners with an elevated LiDAR and camera.

Frames: a CAV's LiDAR and cameras are mounted in its body frame (x forward, y left, z up, origin on the ground
below the box centre); an RSU's LiDAR sits on top of its pole, level, yawed towards the intersection centre, and
its cameras are mounted relative to that LiDAR frame. Dataset ids: OPV2V layout uses the CAV's vehicle id and
-1, -2, ... for RSUs; DAIR layout uses 0 (vehicle) and 1 (infrastructure).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bm2cp.geometry.poses import pose_from_xyz_yaw
from bm2cp.sim import meshes as M
from bm2cp.sim.camera import camera_to_mount
from bm2cp.sim.config import CameraConfig, LidarConfig, SimConfig
from bm2cp.sim.scene import OwnBody
from bm2cp.sim.traffic import VehicleSnapshot
from bm2cp.sim.world import StaticWorld

_CAV_KINDS = ("car", "suv")


@dataclass
class AgentSpec:
    """One agent for the whole scenario.

    Attributes:
        agent_id: dataset id.
        is_infrastructure: True for an RSU.
        lidar: LiDAR settings; cameras: camera settings.
        vehicle_id: the CAV's vehicle id (None for an RSU).
        structure_id: the RSU pole's object id (None for a CAV).
        rsu_pose: RSU pole foot pose (4x4 -> world, yawed towards the intersection), None for a CAV.
        rsu_mesh: the RSU structure triangles (world frame), None for a CAV.
    """

    agent_id: int
    is_infrastructure: bool
    lidar: LidarConfig
    cameras: list[CameraConfig]
    vehicle_id: int | None = None
    structure_id: int | None = None
    rsu_pose: np.ndarray | None = None
    rsu_mesh: M.MeshSoup | None = None
    rsu_height: float = 0.0

    def body(self, snap: VehicleSnapshot) -> tuple[np.ndarray, OwnBody]:
        """(carrier pose 4x4 -> world, the body the agent's sensors must not see) at this snapshot."""
        if self.is_infrastructure:
            return self.rsu_pose, OwnBody(self.structure_id, self.rsu_pose, np.array([0.7, 0.7, self.rsu_height]))
        i = int(np.flatnonzero(snap.ids == self.vehicle_id)[0])
        return snap.poses[i], OwnBody(self.vehicle_id, snap.poses[i], snap.models[i].size)

    def lidar_pose(self, carrier: np.ndarray, body: OwnBody) -> np.ndarray:
        """LiDAR -> world: ``(mount_x, mount_y)`` in the carrier frame, ``roof_clearance`` above the carrier's top
        (``body.size[2]``: a vehicle's roof, an RSU's housing)."""
        m = np.eye(4)
        m[:3, 3] = (self.lidar.mount_x, self.lidar.mount_y, float(body.size[2]) + self.lidar.roof_clearance)
        return carrier @ m

    def camera_poses(self, carrier: np.ndarray, body: OwnBody) -> list[np.ndarray]:
        """OpenCV camera -> world for each camera (RSU: mounted in the LiDAR frame; vehicle: in the body frame,
        ``above_roof`` cameras with their height counted from the roof)."""
        if self.is_infrastructure:
            mount = self.lidar_pose(carrier, body)
            return [mount @ camera_to_mount(c) for c in self.cameras]
        out = []
        for c in self.cameras:
            m = camera_to_mount(c)
            if c.above_roof:
                m[2, 3] += float(body.size[2])
            out.append(carrier @ m)
        return out


def _rsu(world: StaticWorld, near_xy: np.ndarray, k: int, cfg: SimConfig, rng: np.random.Generator,
         agent_id: int, used: set[int]) -> AgentSpec | None:
    roads = world.roads
    nodes = [n for n in np.flatnonzero(roads.signalised) if n not in used]
    if not nodes:
        return None
    d = np.linalg.norm(roads.node_xy[nodes] - near_xy, axis=1)
    node = nodes[int(np.argmin(d))]
    used.add(node)
    cx, cy = roads.node_xy[node]
    sx, sy = rng.choice([-1.0, 1.0], 2)
    # On the corner's sidewalk, off the diagonal so the traffic-light pole at the corner does not stand in
    # front of the sensors, yawed towards the intersection centre.
    off = roads.half_width + cfg.agents.rsu_offset + 1.2
    px, py = cx + sx * off, cy + sy * (off + 2.5)
    kerb = world.roads.cfg.kerb_height
    yaw = float(np.arctan2(cy - py, cx - px))
    pose = pose_from_xyz_yaw(px, py, kerb, yaw)
    h = cfg.agents.rsu_height
    sid = -2 - k
    pole = M.cylinder(base=(0.0, 0.0, 0.0), radius=0.16, height=h - 0.25, sections=8, material=M.POLE,
                      color=(0.4, 0.41, 0.42), object_id=sid)
    housing = M.box(center=(0.0, 0.0, h - 0.15), size=(0.5, 0.5, 0.3), material=M.POLE, color=(0.8, 0.8, 0.78),
                    object_id=sid)
    mesh = M.merge([pole, housing]).transformed(pose)
    return AgentSpec(agent_id=agent_id, is_infrastructure=True, lidar=cfg.rsu_lidar, cameras=list(cfg.rsu_cameras),
                     structure_id=sid, rsu_pose=pose, rsu_mesh=mesh, rsu_height=h)


def assign_lidars(specs: list[AgentSpec], *, cfg: SimConfig, rng: np.random.Generator) -> None:
    """Give each CAV ``cfg.sparse_lidar`` with probability ``cfg.agents.sparse_lidar_prob`` (in place).

    One draw per CAV whatever the probability, so the choice of one agent never shifts another's.
    """
    for spec in specs:
        if spec.is_infrastructure:
            continue
        if rng.random() < cfg.agents.sparse_lidar_prob and cfg.sparse_lidar is not None:
            spec.lidar = cfg.sparse_lidar


def choose_agents(*, cfg: SimConfig, world: StaticWorld, snap: VehicleSnapshot,
                  rng: np.random.Generator) -> list[AgentSpec]:
    """Ego first, then the other CAVs (nearest first), then RSUs; raises ValueError when no CAV can be found."""
    a = cfg.agents
    cand = np.flatnonzero(snap.moving & np.isin([m.kind for m in snap.models], _CAV_KINDS))
    if cand.size == 0:
        raise ValueError("no moving car in the world to serve as a connected vehicle; raise traffic density")
    xy = snap.poses[cand, :2, 3]
    x0, y0, x1, y1 = world.roads.extent
    inner = (xy[:, 0] > x0 + 25) & (xy[:, 0] < x1 - 25) & (xy[:, 1] > y0 + 25) & (xy[:, 1] < y1 - 25)
    want = int(rng.integers(a.min_cavs, a.max_cavs + 1))
    n_rsu = 1 if (a.rsu_prob > 0 and rng.random() < a.rsu_prob) else 0
    if n_rsu:  # a roadside unit is only useful to an ego approaching its intersection
        nodes = world.roads.node_xy[world.roads.signalised]
        near_node = np.linalg.norm(xy[:, None] - nodes[None], axis=-1).min(axis=1) < 35.0
        if (inner & near_node).any():
            inner = inner & near_node
    order = rng.permutation(np.flatnonzero(inner) if inner.any() else np.arange(cand.size))
    best: tuple[int, np.ndarray] | None = None
    for e in order[:60]:
        d = np.linalg.norm(xy - xy[e], axis=1)
        near = np.flatnonzero((d > 6.0) & (d < a.max_distance))
        if best is None or near.size > best[1].size:
            best = (int(e), near)
        if near.size >= want - 1:
            break
    ego, near = best
    others = rng.permutation(near)[: want - 1]
    others = others[np.argsort(np.linalg.norm(xy[others] - xy[ego], axis=1))]
    chosen = [cand[ego]] + [cand[o] for o in others]
    dair = cfg.format == "dair"
    specs = [AgentSpec(agent_id=(k if dair else int(snap.ids[i])), is_infrastructure=False, lidar=cfg.lidar,
                       cameras=list(cfg.cameras), vehicle_id=int(snap.ids[i])) for k, i in enumerate(chosen)]
    used: set[int] = set()
    for k in range(n_rsu):
        spec = _rsu(world, xy[ego], k, cfg, rng, 1 if dair else -1 - k, used)
        if spec is not None:
            specs.append(spec)
    return specs
