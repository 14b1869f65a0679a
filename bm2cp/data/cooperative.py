"""From a :class:`ScenarioFrame` to a :class:`CooperativeSample`: ego choice, communication range, max agents,
GT merged in the ego frame, localization noise, time delay and sensor availability.

Choices (the field's conventions, OpenCOOD family, where the paper is silent):

- Agents are related by their LiDAR poses. A collaborator is in range when the 2-D distance between its LiDAR
  and the ego's LiDAR, from the *clean current* poses (a physical property of the radio link), is at most
  ``comm_range``; the nearest ``max_agents - 1`` are kept, ordered nearest first (ties: dataset order).
- GT is what the ego must detect *now*: the boxes that the ego and the in-range collaborators list at the
  current timestamp, moved into the ego frame with clean current poses, deduplicated by object id (first listing
  wins, ego first), kept when all 8 corners lie in ``pc_range`` (or in the wider ``gt_range`` a caller passes
  when it augments the sample and filters to ``pc_range`` afterwards, as the dataset does). Collaborators' own
  vehicles are included because the other agents list them. GT does not depend on noise, delay or the sensor setting, so the rows of a noise or
  missing-sensor table are scored against the same objects.
- Localization noise: each collaborator's shared LiDAR pose gets Gaussian ``dx, dy`` (std ``noise_xy_std`` m) and a
  rotation ``dyaw`` about the world z axis through the sensor (std ``noise_yaw_std`` degrees), as OpenCOOD adds it to
  ``[x, y, yaw]``. It is drawn fresh per (seed, scenario, timestamp, agent id, epoch) from its own seeded stream, so
  an agent's noise does not change when another agent is dropped. The ego's pose is the reference and stays clean.
- Time delay: a collaborator's data (points, cameras, own boxes, LiDAR pose) come from the frame ``time_delay``
  frames earlier; ``to_ego`` maps that earlier sensor frame into the current ego frame (exact for static scenes,
  which is what a receiver can do with a timestamped message). A collaborator absent from the earlier frame is
  dropped. The dataset clamps at the scenario's first frame and records the delay actually applied.
- Sensors: :class:`~bm2cp.data.sensors.SensorSetting` removes modalities; a collaborator left without any sensor is
  dropped. The ego is never dropped (the sample is defined in its frame, and it receives even when it senses
  nothing), so a model must accept an ego with ``has_lidar = has_camera = False``.
- Roadside collaborators of a vehicle ego are re-expressed at the ego LiDAR's height (a z-only change of frame of
  their points, boxes, cameras, pose and ``to_ego``; :mod:`bm2cp.data.level_frames`), so that a pillar grid's z
  range, set for a vehicle LiDAR, holds the road under a pole-mounted LiDAR (``level_infrastructure``).
- ``agents[k].lidar_pose`` stays the clean (GT) pose, for evaluation and pictures; a model must relate agents only
  through ``to_ego`` (what they share), or it would see through the localization noise.
- Random ego (training): drawn uniformly among the vehicles (not roadside units, as in the benchmarks where the ego
  is a vehicle) that keep a sensor as ego; among all agents when no vehicle qualifies.
"""

from __future__ import annotations

import dataclasses
import zlib
from dataclasses import dataclass

import numpy as np

from bm2cp.config import ranged
from bm2cp.data.sample import CooperativeSample
from bm2cp.data.level_frames import ego_height_offset, shift_agent_frame, z_shift
from bm2cp.data.sensors import SensorSetting, has_any_sensor
from bm2cp.data.types import AgentFrame, ScenarioFrame
from bm2cp.errors import ConfigError
from bm2cp.geometry.boxes import boxes_in_range, transform_boxes
from bm2cp.geometry.poses import relative_transform

#: The ``lite`` evaluation range ``[x_min, y_min, z_min, x_max, y_max, z_max]`` (the lite BEV grid of ``configs/models/pointpillars_lite.yaml``).
LITE_PC_RANGE = (-51.2, -25.6, -3.0, 51.2, 25.6, 1.0)

_U32 = 0xFFFFFFFF
#: Largest localization noise std accepted: 100 m and 180 degrees, far beyond any study (the field's go to
#: 0.6 m / 0.6 degrees); a larger std only scatters the collaborators over the map.
MAX_NOISE_XY_M = 100.0
MAX_NOISE_YAW_DEG = 180.0


@dataclass(kw_only=True)
class CooperativeConfig:
    """How a cooperative sample is formed from a scenario frame.

    Attributes:
        comm_range: communication range in metres (2-D distance of LiDAR poses).
        max_agents: at most this many agents per sample, ego included.
        pc_range: evaluation range ``[x_min, y_min, z_min, x_max, y_max, z_max]`` in the ego frame (m).
        ego_id: dataset id of the ego at test time; ``None`` = the frame's first agent.
        random_ego_in_training: draw a random ego per item in training mode (else the test-time ego).
        noise_xy_std: std (m) of the Gaussian localization noise on x and y of every collaborator.
        noise_yaw_std: std (degrees) of the Gaussian noise on the collaborators' yaw.
        noise_seed: seed of the noise streams.
        time_delay: delay, in frames, of the collaborators' data.
        sensors: sensor availability setting (see :mod:`bm2cp.data.sensors`), ``""`` = every sensor kept.
        max_cameras: keep only each agent's first N cameras in dataset order (OPV2V: front, right, left,
            back), as in the paper's number-of-cameras study; ``None`` keeps all.
        level_infrastructure: re-express each roadside collaborator of a vehicle ego in a frame at the ego
            LiDAR's height (z only; :mod:`bm2cp.data.level_frames`), so that the pillar z range holds its road.
    """

    comm_range: float = ranged(70.0, gt=0.0, le=10_000.0)
    max_agents: int = ranged(5, ge=1, le=64)
    pc_range: tuple[float, float, float, float, float, float] = ranged(LITE_PC_RANGE, ge=-1000.0, le=1000.0)
    ego_id: int | None = ranged(None, ge=-2**31, lt=2**31)
    random_ego_in_training: bool = True
    noise_xy_std: float = ranged(0.0, ge=0.0, le=MAX_NOISE_XY_M)
    noise_yaw_std: float = ranged(0.0, ge=0.0, le=MAX_NOISE_YAW_DEG)
    noise_seed: int = ranged(0, ge=0, le=_U32)
    time_delay: int = ranged(0, ge=0, le=1000)
    sensors: str = ""
    max_cameras: int | None = ranged(None, ge=1, le=64)
    level_infrastructure: bool = True

    def __post_init__(self) -> None:
        if not self.comm_range > 0:
            raise ConfigError(f"comm_range: {self.comm_range} must be positive")
        if self.max_agents < 1:
            raise ConfigError(f"max_agents: {self.max_agents} must be at least 1")
        r = tuple(float(v) for v in self.pc_range)
        if len(r) != 6 or not all(r[i] < r[i + 3] for i in range(3)):
            raise ConfigError(f"pc_range: {self.pc_range} is not [x_min, y_min, z_min, x_max, y_max, z_max]")
        self.pc_range = r  # type: ignore[assignment]
        if self.noise_xy_std < 0 or self.noise_yaw_std < 0:
            raise ConfigError(f"noise std must be >= 0, got xy {self.noise_xy_std}, yaw {self.noise_yaw_std}")
        if self.time_delay < 0:
            raise ConfigError(f"time_delay: {self.time_delay} must be >= 0 frames")
        SensorSetting.parse(self.sensors)  # a bad string fails at config time, naming the item
        if self.max_cameras is not None and self.max_cameras < 1:
            raise ConfigError(f"max_cameras: {self.max_cameras} must be at least 1 (or null for every camera)")

    @property
    def sensor_setting(self) -> SensorSetting:
        return SensorSetting.parse(self.sensors)

    @property
    def has_noise(self) -> bool:
        return self.noise_xy_std > 0 or self.noise_yaw_std > 0


def noisy_pose(pose: np.ndarray, dx: float, dy: float, dyaw: float) -> np.ndarray:
    """``pose`` (4x4 sensor -> world) shifted by ``(dx, dy)`` in the world and turned by ``dyaw`` (rad) about the
    world z axis through the sensor."""
    c, s = np.cos(dyaw), np.sin(dyaw)
    rz = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    out = np.array(pose, dtype=np.float64, copy=True)
    out[:3, :3] = rz @ out[:3, :3]
    out[0, 3] += dx
    out[1, 3] += dy
    return out


class CooperativeSampleBuilder:
    """Builds :class:`CooperativeSample` s from frames; stateless apart from its config (picklable)."""

    def __init__(self, *, config: CooperativeConfig) -> None:
        self.config = config
        self.sensors = config.sensor_setting

    # -- ego -------------------------------------------------------------------------------------------------
    def choose_ego(self, frame: ScenarioFrame, *, rng: np.random.Generator | None = None) -> int:
        """The ego id: random (with ``rng``, training) or the configured / first agent (``rng=None``)."""
        if not frame.agents:
            raise ValueError(f"scenario {frame.scenario} frame {frame.timestamp} has no agents")
        if rng is None or not self.config.random_ego_in_training:
            ego_id = frame.ego.agent_id if self.config.ego_id is None else self.config.ego_id
            if ego_id not in frame.agents:
                raise ValueError(f"ego id {ego_id} is not an agent of scenario {frame.scenario} frame "
                                 f"{frame.timestamp} (agents {frame.agent_ids})")
            return ego_id
        usable = [a for a in frame.agents.values() if has_any_sensor(self.sensors.apply(a, is_ego=True))]
        vehicles = [a for a in usable if not a.is_infrastructure]
        pool = vehicles or usable or list(frame.agents.values())
        return pool[int(rng.integers(len(pool)))].agent_id

    # -- noise -----------------------------------------------------------------------------------------------
    def pose_noise(self, scenario: str, timestamp: int, agent_id: int, epoch: int = 0) -> tuple[float, float, float]:
        """``(dx, dy, dyaw_rad)`` of one collaborator at one frame; zeros when noise is off."""
        cfg = self.config
        if not cfg.has_noise:
            return 0.0, 0.0, 0.0
        seq = np.random.SeedSequence([cfg.noise_seed & _U32, zlib.crc32(scenario.encode()), timestamp & _U32,
                                      agent_id & _U32, epoch & _U32])
        z = np.random.default_rng(seq).standard_normal(3)
        return (float(z[0] * cfg.noise_xy_std), float(z[1] * cfg.noise_xy_std),
                float(np.radians(z[2] * cfg.noise_yaw_std)))

    # -- selection -------------------------------------------------------------------------------------------
    def select_collaborators(self, frame: ScenarioFrame, ego_id: int) -> list[int]:
        """Ids of the collaborators in comm range, nearest first, at most ``max_agents - 1``."""
        ids = [i for i in frame.agents if i != ego_id]
        if not ids or self.config.max_agents <= 1:
            return []
        ego_xy = frame.agents[ego_id].lidar_pose[:2, 3]
        xy = np.stack([frame.agents[i].lidar_pose[:2, 3] for i in ids])
        dist = np.linalg.norm(xy - ego_xy, axis=1)
        order = np.argsort(dist, kind="stable")
        keep = [ids[k] for k in order if dist[k] <= self.config.comm_range]
        return keep[: self.config.max_agents - 1]

    def merge_gt(self, frame: ScenarioFrame, ego_id: int, agent_ids: list[int], *,
                 gt_range: tuple[float, ...] | None = None) -> tuple[np.ndarray, np.ndarray]:
        """GT boxes (M, 7) float64 in the ego frame (clean current poses) and ids (M,) int64, merged by id over
        ``[ego_id] + agent_ids``, inside ``gt_range`` (all 8 corners; default ``pc_range``)."""
        ego_pose = frame.agents[ego_id].lidar_pose
        boxes, ids = [], []
        for aid in [ego_id, *agent_ids]:
            agent = frame.agents[aid]
            b = np.asarray(agent.boxes, dtype=np.float64).reshape(-1, 7)
            if len(b) == 0:
                continue
            boxes.append(b if aid == ego_id else transform_boxes(b, relative_transform(agent.lidar_pose, ego_pose)))
            ids.append(np.asarray(agent.box_ids, dtype=np.int64).reshape(-1))
        if not boxes:
            return np.zeros((0, 7)), np.zeros((0,), dtype=np.int64)
        all_boxes, all_ids = np.concatenate(boxes), np.concatenate(ids)
        _, first = np.unique(all_ids, return_index=True)
        first = np.sort(first)
        all_boxes, all_ids = all_boxes[first], all_ids[first]
        keep = self.config.pc_range if gt_range is None else gt_range
        inside = np.asarray(boxes_in_range(all_boxes, np.asarray(keep, dtype=np.float64), mode="all_corners"), bool)
        return all_boxes[inside], all_ids[inside]

    def _keep_sensors(self, agent: AgentFrame, *, is_ego: bool) -> AgentFrame:
        """The sensor setting, then at most ``max_cameras`` cameras."""
        agent = self.sensors.apply(agent, is_ego=is_ego)
        n = self.config.max_cameras
        if n is None or agent.cameras is None or len(agent.cameras) <= n:
            return agent
        return dataclasses.replace(agent, cameras=list(agent.cameras[:n]))

    # -- the sample ------------------------------------------------------------------------------------------
    def build(self, frame: ScenarioFrame, *, ego_id: int | None = None, delayed_frame: ScenarioFrame | None = None,
              applied_delay: int | None = None, epoch: int = 0,
              gt_range: tuple[float, ...] | None = None) -> CooperativeSample:
        """One sample with ego ``ego_id`` (default :meth:`choose_ego` without randomness).

        Args:
            frame: the current frame (ego data and GT).
            delayed_frame: the frame the collaborators' data come from; required when ``time_delay > 0``
                (the dataset passes it), ignored otherwise.
            applied_delay: frames between the two (default ``config.time_delay``), recorded in the sample.
            epoch: mixes the training epoch into the noise streams (0 at test).
            gt_range: range of the GT filter (default ``pc_range``); wider when the caller augments and then
                filters to ``pc_range`` (:func:`bm2cp.data.augment.covering_range`).
        """
        if ego_id is None:
            ego_id = self.choose_ego(frame)
        elif ego_id not in frame.agents:
            raise ValueError(f"ego id {ego_id} is not an agent of scenario {frame.scenario} frame "
                             f"{frame.timestamp} (agents {frame.agent_ids})")
        delay = 0
        source = frame
        if self.config.time_delay > 0:
            if delayed_frame is None:
                raise ValueError(f"time_delay = {self.config.time_delay} frames but no delayed frame was given for "
                                 f"scenario {frame.scenario} frame {frame.timestamp}")
            source = delayed_frame
            delay = self.config.time_delay if applied_delay is None else int(applied_delay)

        selected = self.select_collaborators(frame, ego_id)
        gt_boxes, gt_ids = self.merge_gt(frame, ego_id, selected, gt_range=gt_range)

        ego = frame.agents[ego_id]
        agents: list[AgentFrame] = [self._keep_sensors(ego, is_ego=True)]
        for aid in selected:
            data = source.agents.get(aid)
            if data is None:
                continue
            data = self._keep_sensors(data, is_ego=False)
            if has_any_sensor(data):
                agents.append(data)

        to_ego = np.tile(np.eye(4), (len(agents), 1, 1))
        to_ego_clean = to_ego.copy()
        for k, agent in enumerate(agents[1:], start=1):
            to_ego_clean[k] = relative_transform(agent.lidar_pose, ego.lidar_pose)
            dx, dy, dyaw = self.pose_noise(frame.scenario, frame.timestamp, agent.agent_id, epoch)
            shared = noisy_pose(agent.lidar_pose, dx, dy, dyaw) if (dx or dy or dyaw) else agent.lidar_pose
            to_ego[k] = relative_transform(shared, ego.lidar_pose)
            if self.config.level_infrastructure and agent.is_infrastructure and not ego.is_infrastructure:
                dz = ego_height_offset(to_ego[k])
                agents[k] = shift_agent_frame(agent, dz)
                to_ego[k] = to_ego[k] @ z_shift(-dz)
                to_ego_clean[k] = to_ego_clean[k] @ z_shift(-dz)

        return CooperativeSample(
            scenario=frame.scenario,
            timestamp=frame.timestamp,
            ego_id=ego_id,
            agents=agents,
            to_ego=to_ego,
            to_ego_clean=to_ego_clean,
            gt_boxes=gt_boxes,
            gt_ids=gt_ids,
            augmentation=np.eye(4),
            time_delay=delay,
        )
