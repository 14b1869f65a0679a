"""One scenario: world, traffic, agents and sensors over time -> :class:`SimFrame` objects at 10 Hz.

Reproducibility: a scenario is fully determined by ``(preset, base seed, split, index)``. Its seed comes from
``SeedSequence([base_seed, split_code, index])``, so the three splits draw from disjoint seed streams; separate
child streams feed the world, the traffic, the agent choice and the sensor noise, so changing a sensor setting
does not move a single building. Scenario folder names are OPV2V-style ``YYYY_MM_DD_HH_MM_SS`` dates derived
from the same numbers. OPV2V timestamps are CARLA frame numbers: the simulation ticks at 20 Hz and every second
tick is saved (steps of 2, 10 Hz). DAIR frame ids are made unique across the dataset from split and index.

GT (OPV2V rule): each agent lists the vehicles (other than itself) that its own LiDAR hit at least once, boxes
in its LiDAR frame; merging the agents' lists by id gives the vehicles hit by some agent.
"""

from __future__ import annotations

import datetime as dt
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from bm2cp.data.types import AgentFrame, CameraView, ScenarioFrame
from bm2cp.geometry.poses import relative_transform
from bm2cp.sim.agents import AgentSpec, assign_lidars, choose_agents
from bm2cp.sim.camera import camera_rays, intrinsic_of, render_cameras
from bm2cp.sim.config import SimConfig
from bm2cp.sim.lidar import scan
from bm2cp.sim.meshes import rotate
from bm2cp.sim.scene import FrameScene
from bm2cp.sim.traffic import Traffic
from bm2cp.sim.world import build_world

SPLIT_CODES = {"train": 0, "validate": 1, "test": 2}


@dataclass
class ScenarioSpec:
    """What to simulate: split, index within the split, derived seed and folder name, number of frames."""

    split: str
    index: int
    seed: int
    name: str
    frames: int


def make_spec(base_seed: int, split: str, index: int, frames: int) -> ScenarioSpec:
    if split not in SPLIT_CODES:
        raise ValueError(f"split must be one of {sorted(SPLIT_CODES)}, got {split!r}")
    seed = int(np.random.SeedSequence([base_seed, SPLIT_CODES[split], index]).generate_state(1, np.uint64)[0])
    day0 = int(np.random.SeedSequence([base_seed, SPLIT_CODES[split]]).generate_state(1)[0]) % 600
    start = dt.datetime(2020, 1, 1) + dt.timedelta(days=day0, hours=8)
    when = start + dt.timedelta(minutes=17 * index, seconds=seed % 60)
    return ScenarioSpec(split=split, index=index, seed=seed, name=when.strftime("%Y_%m_%d_%H_%M_%S"), frames=frames)


@dataclass
class FrameTruth:
    """Everything the simulator knows at one time (for GT checks and statistics).

    Attributes:
        ids: (N,) vehicle ids; boxes_world: (N, 7) world boxes; classes: N dataset class names.
        agent_ids: the agents in frame order.
        lidar_hits: (A, N) points each agent's LiDAR put on each vehicle.
        camera_pixels: (A, N) pixels each agent's cameras see of each vehicle.
        carrier_vehicle: (A,) vehicle id carrying each agent (-1 for an RSU).
        scans_face: per agent, the scene triangle index of each LiDAR point (tests).
        scene: the frame's ray-casting scene (only with ``keep_scene``, for tests).
        camera_object_ids: per agent, per camera, the (H, W) object id image (only with ``keep_scene``).
    """

    ids: np.ndarray
    boxes_world: np.ndarray
    classes: list[str]
    agent_ids: list[int]
    lidar_hits: np.ndarray
    camera_pixels: np.ndarray
    carrier_vehicle: np.ndarray
    scans_face: list[np.ndarray]
    scene: FrameScene | None = None
    camera_object_ids: list[list[np.ndarray]] | None = None


@dataclass
class SimFrame:
    frame: ScenarioFrame
    truth: FrameTruth


def _to_frame_boxes(boxes_world: np.ndarray, lidar_pose: np.ndarray) -> np.ndarray:
    inv = np.linalg.inv(lidar_pose)
    out = boxes_world.copy()
    out[:, :3] = rotate(boxes_world[:, :3], inv[:3, :3]) + inv[:3, 3]
    yaw = boxes_world[:, 6] - np.arctan2(lidar_pose[1, 0], lidar_pose[0, 0])
    out[:, 6] = np.arctan2(np.sin(yaw), np.cos(yaw))
    return out


class ScenarioSimulator:
    """Builds the scenario on construction; :meth:`frames` yields its frames in time order."""

    def __init__(self, *, cfg: SimConfig, spec: ScenarioSpec, keep_scene: bool = False) -> None:
        self.cfg, self.spec, self.keep_scene = cfg, spec, keep_scene
        ss = np.random.SeedSequence(spec.seed)
        # The LiDAR-model stream is the fifth child: the first four (spawned by index) stay what they were.
        world_ss, traffic_ss, agent_ss, noise_ss, rig_ss = ss.spawn(5)
        self.world = build_world(cfg=cfg.world, traffic=cfg.traffic, rng=np.random.default_rng(world_ss))
        self.traffic = Traffic(world=self.world, cfg=cfg.traffic, rng=np.random.default_rng(traffic_ss))
        for _ in range(cfg.traffic.warmup_steps):
            self.traffic.step()
        agent_rng = np.random.default_rng(agent_ss)
        self.agents: list[AgentSpec] = choose_agents(cfg=cfg, world=self.world, snap=self.traffic.snapshot(),
                                                     rng=agent_rng)
        assign_lidars(self.agents, cfg=cfg, rng=np.random.default_rng(rig_ss))
        # Readers take agent folders in name order (OpenCOOD's) and call the first the ego: give the chosen
        # CAVs their ids in that order so the ego that was picked for its neighbours stays the ego.
        chosen = [a.vehicle_id for a in self.agents if a.vehicle_id is not None]
        mapping = dict(zip(chosen, sorted(chosen, key=str)))
        self.traffic.renumber(mapping)
        for a in self.agents:
            if a.vehicle_id is not None:
                a.vehicle_id = mapping[a.vehicle_id]
                if cfg.format != "dair":
                    a.agent_id = a.vehicle_id
        elev = np.radians(agent_rng.uniform(cfg.render.sun_elevation_min, cfg.render.sun_elevation_max))
        az = agent_rng.uniform(0, 2 * np.pi)
        self.sun = np.array([np.cos(elev) * np.cos(az), np.cos(elev) * np.sin(az), np.sin(elev)])
        self.noise_rng = np.random.default_rng(noise_ss)
        self.rsu_meshes = [a.rsu_mesh for a in self.agents if a.rsu_mesh is not None]
        self.rays = [camera_rays(a.cameras) for a in self.agents]

    def timestamp(self, k: int) -> int:
        if self.cfg.format == "dair":
            return SPLIT_CODES[self.spec.split] * 300000 + self.spec.index * self.spec.frames + k
        return 60 + 2 * (self.spec.seed % 50) + 2 * k * self.cfg.frame_stride

    def frames(self) -> Iterator[SimFrame]:
        for k in range(self.spec.frames):
            if k > 0:
                for _ in range(self.cfg.frame_stride):
                    self.traffic.step()
            yield self.render_frame(k)

    def render_frame(self, k: int) -> SimFrame:
        """Sense the current traffic state with every agent."""
        snap = self.traffic.snapshot()
        scene = FrameScene(static=self.world.mesh, vehicles=snap, extra=self.rsu_meshes)
        boxes_world = snap.boxes_world()
        classes = [m.dataset_class for m in snap.models]
        id_to_col = {int(v): i for i, v in enumerate(snap.ids)}
        n = len(snap.ids)
        hits = np.zeros((len(self.agents), n), np.int64)
        pixels = np.zeros((len(self.agents), n), np.int64)
        agents: dict[int, AgentFrame] = {}
        faces, object_images = [], []
        for a_idx, spec in enumerate(self.agents):
            carrier, body = spec.body(snap)
            lidar_pose = spec.lidar_pose(carrier, body)
            sweep = scan(scene=scene, world=self.world, cfg=spec.lidar, lidar_pose=lidar_pose, body=body,
                         rng=self.noise_rng)
            faces.append(sweep.face)
            veh = sweep.object_id[sweep.object_id >= 0]
            cols = np.array([id_to_col[int(v)] for v in np.unique(veh)], dtype=np.int64)
            counts = np.unique(veh, return_counts=True)[1]
            hits[a_idx, cols] = counts
            cams = None
            if not spec.cameras:
                object_images.append([])
            if spec.cameras:
                cam_world = spec.camera_poses(carrier, body)
                renders = render_cameras(scene=scene, world=self.world, rays=self.rays[a_idx], cam_to_world=cam_world,
                                         body=body, sun=self.sun, cfg=self.cfg.render, rng=self.noise_rng)
                cams = []
                object_images.append([r.object_id for r in renders])
                for c, pose, r in zip(spec.cameras, cam_world, renders):
                    cams.append(CameraView(name=c.name, image=r.image, intrinsic=intrinsic_of(c),
                                           cam_to_lidar=relative_transform(pose, lidar_pose),
                                           depth=r.depth if self.cfg.write_depth else None))
                    seen = r.object_id[r.object_id >= 0]
                    if seen.size:
                        u, cnt = np.unique(seen, return_counts=True)
                        pixels[a_idx, [id_to_col[int(v)] for v in u]] += cnt
            own = -1 if spec.vehicle_id is None else id_to_col[spec.vehicle_id]
            keep = hits[a_idx] > 0
            if own >= 0:
                keep[own] = False
            sel = np.flatnonzero(keep)
            speed = 0.0 if own < 0 else float(snap.speeds[own] * 3.6)
            agents[spec.agent_id] = AgentFrame(
                agent_id=spec.agent_id, lidar_pose=lidar_pose, points=sweep.points, cameras=cams,
                boxes=_to_frame_boxes(boxes_world[sel], lidar_pose), box_ids=snap.ids[sel].astype(np.int64),
                box_classes=[classes[i] for i in sel], is_infrastructure=spec.is_infrastructure,
                vehicle_pose=None if spec.is_infrastructure else carrier, speed=speed)
        frame = ScenarioFrame(scenario=self.spec.name, timestamp=self.timestamp(k), agents=agents,
                              split=self.spec.split)
        carriers = np.array([-1 if s.vehicle_id is None else s.vehicle_id for s in self.agents], dtype=np.int64)
        truth = FrameTruth(ids=snap.ids.copy(), boxes_world=boxes_world, classes=classes,
                           agent_ids=[s.agent_id for s in self.agents], lidar_hits=hits, camera_pixels=pixels,
                           carrier_vehicle=carriers, scans_face=faces, scene=scene if self.keep_scene else None,
                           camera_object_ids=object_images if self.keep_scene else None)
        return SimFrame(frame=frame, truth=truth)
