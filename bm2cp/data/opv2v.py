"""OPV2V (and V2XSet, same layout) reader and writer.

Layout (the OPV2V release, Xu et al. ICRA 2022, as OpenCOOD reads it)::

    <root>/<split>/<scenario>/data_protocol.yaml
    <root>/<split>/<scenario>/<cav_id>/<t:06d>.yaml | .pcd | _camera{0..3}.png [| _camera{i}_depth.png]

Conversions at this boundary (CARLA is left-handed x forward, y right, z up, degrees):

- poses ``[x, y, z, roll, yaw, pitch]`` -> 4x4 right-handed with :func:`carla_to_matrix` (and back);
- points: the CARLA LiDAR frame is left-handed too, so ``y`` is negated on read and on write;
- camera -> LiDAR is rebuilt from ``cords`` (camera world pose) and the UE4 -> OpenCV axis swap, as the
  well-known loader does; ``extrinsic`` (LiDAR -> UE4 camera, left-handed) is only a fallback when ``cords`` is
  missing, and the writer writes both consistently;
- vehicles: centre = ``location + center`` added in the world frame, ``angle`` = [roll, yaw, pitch] degrees,
  ``extent`` = half sizes; each box is expressed in the reading agent's LiDAR frame with yaw = heading of the
  box's x axis projected to that frame's ground plane. The writer writes ``location`` = bottom centre and
  ``center`` = [0, 0, h/2], so the world-frame and the actor-frame readings of ``center`` agree.

Agent order: vehicle folders sorted by name as OpenCOOD does (first = default ego), roadside units (negative
ids) after them. Timestamps of a scenario are those of its first agent; ``load`` includes every agent that has
that timestamp. ``load_points=False`` / ``load_images=False`` give ``points=None`` / ``cameras=None``. What
this leaves out (sensor files without a frame YAML, frames the first agent lacks) is never dropped silently:
:meth:`OPV2VReader.index` warns and :meth:`OPV2VReader.problems` lists it.

Values are checked at this boundary (:mod:`bm2cp.data.opv2v_fields`): ids fit int64, poses, sizes and
calibrations are finite and plausible, ``type`` is a string, boxes have a positive size, and each image's size
matches its intrinsics (CARLA's principal point is the image centre).
"""

from __future__ import annotations

import re
import warnings
from pathlib import Path

import numpy as np

from bm2cp.data.io import (EGO_CAR_BOX, finite_array, read_depth_png, read_image, read_pcd, read_yaml,
                           require_key, write_depth_png, write_image, write_pcd, write_yaml)
from bm2cp.data.opv2v_fields import (MAX_SPEED_KMH, carla_pose, check_principal_point, pinhole_intrinsic,
                                     rigid_transform, vehicle_fields)
from bm2cp.data.types import AgentFrame, CameraView, DatasetIndex, ScenarioFrame
from bm2cp.data.io.files import present
from bm2cp.data.names import check_name, name_problem
from bm2cp.errors import DataFormatError
from bm2cp.geometry.poses import carla_matrix, matrix_to_carla, transform_points

SPLITS = ("train", "validate", "test")
_FLIP_Y = np.diag([1.0, -1.0, 1.0, 1.0])
#: OpenCV camera axes (x right, y down, z forward) expressed in our right-handed camera body frame
#: (x forward, y left, z up): the columns are the OpenCV axes.
CV_TO_BODY = np.array([[0.0, 0.0, 1.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0.0, -1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]])
#: The same swap in CARLA's left-handed UE4 camera axes (x forward, y right, z up).
CV_TO_UE4 = _FLIP_Y @ CV_TO_BODY
_CAMERA_KEY = re.compile(r"^camera([0-9]{1,4})$")
# Frame stems and agent folder names: ASCII digits of at most 18, so every id and timestamp fits int64.
_FRAME_YAML = re.compile(r"^([0-9]{1,18})\.yaml$")
_SENSOR_FILE = re.compile(r"^([0-9]{1,18})(?:\.pcd|_camera[0-9]{1,4}(?:_depth)?\.png)$")
_AGENT_FOLDER = re.compile(r"^-?[0-9]{1,18}$")
_MAX_LISTED = 3


def sort_agent_folders(names: list[str]) -> list[str]:
    """Vehicle folders by name (OpenCOOD's order), then roadside units (negative ids); names that are not an
    integer of at most 18 digits are dropped."""
    ids = [n for n in names if _AGENT_FOLDER.match(n)]
    return sorted(n for n in ids if int(n) >= 0) + sorted((n for n in ids if int(n) < 0), key=lambda n: -int(n))


def vehicles_to_boxes(path: Path, vehicles: dict | None, lidar_pose: np.ndarray
                      ) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """OPV2V ``vehicles`` (CARLA world) -> (M, 7) boxes in the LiDAR frame of ``lidar_pose``, ids, classes."""
    if not vehicles:
        return np.zeros((0, 7)), np.zeros((0,), dtype=np.int64), []
    if not isinstance(vehicles, dict):
        raise DataFormatError(path, f"'vehicles' must be a mapping id -> vehicle, got {type(vehicles).__name__}")
    ids, rows, classes = [], [], []
    for vid, veh in vehicles.items():
        ident, row, cls = vehicle_fields(path, vid, veh)
        ids.append(ident)
        rows.append(row)
        classes.append(cls)
    v = np.stack(rows)
    centre_world = (v[:, 0:3] + v[:, 3:6]) * np.array([1.0, -1.0, 1.0])  # CARLA -> right-handed
    roll_yaw_pitch = np.radians(v[:, 6:9])
    cy, sy = np.cos(roll_yaw_pitch[:, 1]), np.sin(roll_yaw_pitch[:, 1])
    cp, sp = np.cos(roll_yaw_pitch[:, 2]), np.sin(roll_yaw_pitch[:, 2])
    heading_world = np.stack([cp * cy, -cp * sy, sp], axis=1)  # box x axis, right-handed world
    world_to_lidar = np.linalg.inv(lidar_pose)
    centre = transform_points(centre_world, world_to_lidar)
    heading = heading_world @ world_to_lidar[:3, :3].T
    boxes = np.concatenate([centre, 2.0 * v[:, 9:12], np.arctan2(heading[:, 1], heading[:, 0])[:, None]], axis=1)
    return boxes, np.asarray(ids, dtype=np.int64), classes


def boxes_to_vehicles(boxes: np.ndarray, ids: np.ndarray, classes: list[str], lidar_pose: np.ndarray,
                      speeds: dict[int, float] | None = None) -> dict[int, dict]:
    """Inverse of :func:`vehicles_to_boxes`: boxes in the LiDAR frame -> OPV2V ``vehicles`` (CARLA world)."""
    b = np.asarray(boxes, dtype=np.float64).reshape(-1, 7)
    centre = transform_points(b[:, :3], lidar_pose)
    heading = np.stack([np.cos(b[:, 6]), np.sin(b[:, 6]), np.zeros(len(b))], axis=1) @ lidar_pose[:3, :3].T
    heading /= np.linalg.norm(heading, axis=1, keepdims=True)
    yaw = np.degrees(np.arctan2(-heading[:, 1], heading[:, 0]))
    pitch = np.degrees(np.arcsin(np.clip(heading[:, 2], -1.0, 1.0)))
    out = {}
    for k in range(len(b)):
        h = b[k, 5]
        out[int(ids[k])] = {
            "location": [float(centre[k, 0]), float(-centre[k, 1]), float(centre[k, 2] - 0.5 * h)],
            "center": [0.0, 0.0, float(0.5 * h)],
            "angle": [0.0, float(yaw[k]), float(pitch[k])],
            "extent": [float(0.5 * b[k, 3]), float(0.5 * b[k, 4]), float(0.5 * h)],
            "speed": float((speeds or {}).get(int(ids[k]), 0.0)),
            "type": classes[k] if k < len(classes) else "Car",
        }
    return out


def _entries(folder: Path) -> list[Path]:
    """The entries of a dataset folder; an unreadable one is a :class:`DataFormatError` naming it."""
    try:
        return list(folder.iterdir())
    except OSError as exc:
        raise DataFormatError(folder, f"cannot list the folder ({exc.strerror or exc})") from None


class OPV2VReader:
    """Reads an OPV2V / V2XSet folder into typed frames (see the module docstring for every convention).

    Args:
        root: dataset root holding ``train`` / ``validate`` / ``test``.
        drop_ego_points: drop the returns from the agent's own car (x in [-1.95, 2.95], y in [-1.1, 1.1]);
            not applied to roadside units, which have no car around their LiDAR.
    """

    format = "opv2v"

    def __init__(self, root: str | Path, *, drop_ego_points: bool = True) -> None:
        self.root = Path(root)
        self.drop_ego_points = drop_ego_points
        if not self.root.is_dir():
            raise DataFormatError(self.root, "dataset folder not found")

    # ------------------------------------------------------------------------------------------- listing
    def splits(self) -> list[str]:
        return [s for s in SPLITS if (self.root / s).is_dir()]

    def scenarios(self, split: str) -> list[str]:
        """Scenario folders of ``split`` whose names are safe path components (:mod:`bm2cp.data.names`); the
        others are left out and :meth:`bad_names` names them."""
        return sorted(p.name for p in _entries(self.root / split) if p.is_dir() and name_problem(p.name) is None)

    def bad_names(self, split: str) -> list[DataFormatError]:
        """One problem per scenario folder of ``split`` that :meth:`scenarios` leaves out for its name."""
        return [DataFormatError(p, f"scenario folder name {problem}; the folder is left out")
                for p in sorted(_entries(self.root / split)) if p.is_dir() and (problem := name_problem(p.name))]

    def agent_ids(self, split: str, scenario: str) -> list[int]:
        folder = self.root / split / scenario
        return [int(n) for n in sort_agent_folders([p.name for p in _entries(folder) if p.is_dir()])]

    def agent_timestamps(self, split: str, scenario: str, agent_id: int) -> list[int]:
        return self._agent_listing(split, scenario, agent_id)[0]

    def _agent_listing(self, split: str, scenario: str, agent_id: int) -> tuple[list[int], dict[int, list[str]]]:
        """(timestamps with a frame YAML, ascending; timestamp -> names of its sensor files) of one agent."""
        stamps: set[int] = set()
        sensors: dict[int, list[str]] = {}
        for p in _entries(self.root / split / scenario / str(agent_id)):
            if m := _FRAME_YAML.match(p.name):
                stamps.add(int(m.group(1)))
            elif m := _SENSOR_FILE.match(p.name):
                sensors.setdefault(int(m.group(1)), []).append(p.name)
        return sorted(stamps), sensors

    def left_out(self, split: str, scenario: str) -> list[DataFormatError]:
        """What :meth:`index` leaves out of a scenario, one problem per agent folder: frames with sensor files but
        no frame YAML (e.g. a deleted YAML, or a write interrupted before the YAML), and frames that the first
        agent, whose timestamps are the scenario's, lacks."""
        found: list[DataFormatError] = []
        ego: tuple[int, set[int]] | None = None
        for aid in self.agent_ids(split, scenario):
            folder = self.root / split / scenario / str(aid)
            stamps, sensors = self._agent_listing(split, scenario, aid)
            orphans = sorted(set(sensors) - set(stamps))
            if orphans:
                names = sorted(sensors[orphans[0]])
                shown = ", ".join(names[:_MAX_LISTED]) + (", ..." if len(names) > _MAX_LISTED else "")
                found.append(DataFormatError(folder, f"{len(orphans)} frame(s) have sensor files but no frame YAML "
                                                     f"and are left out (first: {shown})"))
            if ego is None:
                ego = (aid, set(stamps))
                continue
            extra = sorted(set(stamps) - ego[1])
            if extra:
                found.append(DataFormatError(folder, f"{len(extra)} frame(s) that the first agent ({ego[0]}) lacks "
                                                     f"are left out (first {extra[0]:06d})"))
        return found

    def problems(self) -> list[DataFormatError]:
        """:meth:`bad_names` and :meth:`left_out` of every scenario of every split."""
        return [p for split in self.splits() for p in self.bad_names(split)] + [
            p for split in self.splits() for scenario in self.scenarios(split) for p in self.left_out(split, scenario)]

    def index(self) -> DatasetIndex:
        """Every split, scenario and timestamp on disk (timestamps of each scenario's first agent). What it
        leaves out is not dropped silently: one warning names the first part and how many there are."""
        timestamps: dict[str, dict[str, list[int]]] = {}
        agents: dict[str, list[int]] = {}
        left_out: list[DataFormatError] = []
        for split in self.splits():
            timestamps[split] = {}
            left_out += self.bad_names(split)
            for scenario in self.scenarios(split):
                ids = self.agent_ids(split, scenario)
                agents[scenario] = ids
                timestamps[split][scenario] = self.agent_timestamps(split, scenario, ids[0]) if ids else []
                left_out += self.left_out(split, scenario)
        if left_out:
            more = f" ({len(left_out) - 1} more folders)" if len(left_out) > 1 else ""
            warnings.warn(f"{left_out[0]}{more}; bm2cp check-dataset lists them all", stacklevel=2)
        return DatasetIndex(root=str(self.root), format=self.format, timestamps=timestamps, agents=agents)

    def frame_path(self, split: str, scenario: str, agent_id: int, timestamp: int, suffix: str) -> Path:
        """Path of one agent's file at one timestamp, e.g. suffix ``.yaml``, ``.pcd``, ``_camera0.png``.

        OPV2V writes six digits, V2XSet five: the stem is the first width whose YAML exists (six by default).
        """
        folder = self.root / split / scenario / str(agent_id)
        stem = f"{timestamp:06d}"
        if not present(folder / f"{stem}.yaml"):
            # other zero-padded widths (the listing takes any stem of up to 18 digits, e.g. 7-digit ones)
            widths = [f"{timestamp:05d}", str(timestamp)] + [f"{timestamp:0{w}d}" for w in range(7, 19)]
            stem = next((s for s in widths if present(folder / f"{s}.yaml")), stem)
        return folder / f"{stem}{suffix}"

    # ------------------------------------------------------------------------------------------- loading
    def load(self, split: str, scenario: str, timestamp: int, *, load_points: bool = True,
             load_images: bool = True) -> ScenarioFrame:
        """All agents of a scenario that have ``timestamp``, in dataset order."""
        check_name(self.root / split, scenario, "scenario")
        folder = self.root / split / scenario
        if not folder.is_dir():
            raise DataFormatError(folder, "scenario folder not found")
        agents = {}
        for aid in self.agent_ids(split, scenario):
            # present, not is_file: a folder, FIFO or broken link where a frame YAML should be is an error of
            # that agent, never a silent change of the ego
            if present(self.frame_path(split, scenario, aid, timestamp, ".yaml")):
                agents[aid] = self.load_agent(split, scenario, aid, timestamp, load_points=load_points,
                                              load_images=load_images)
        if not agents:
            raise DataFormatError(folder, f"no agent has frame {timestamp:06d}")
        return ScenarioFrame(scenario=scenario, timestamp=int(timestamp), agents=agents, split=split)

    def load_agent(self, split: str, scenario: str, agent_id: int, timestamp: int, *, load_points: bool = True,
                   load_images: bool = True) -> AgentFrame:
        """One agent's frame; the PCD and camera files are optional (missing sensor -> None)."""
        ypath = self.frame_path(split, scenario, agent_id, timestamp, ".yaml")
        meta = read_yaml(ypath)
        lidar_pose = carla_pose(ypath, require_key(ypath, meta, "lidar_pose"), "lidar_pose")
        vehicle_pose = None
        if meta.get("true_ego_pos") is not None:
            vehicle_pose = carla_pose(ypath, meta["true_ego_pos"], "true_ego_pos")
        speed = float(finite_array(ypath, meta.get("ego_speed", 0.0), (1,), "ego_speed", bound=MAX_SPEED_KMH)[0])
        boxes, ids, classes = vehicles_to_boxes(ypath, meta.get("vehicles"), lidar_pose)
        is_rsu = agent_id < 0

        points = None
        pcd = self.frame_path(split, scenario, agent_id, timestamp, ".pcd")
        if load_points and present(pcd):
            points = read_pcd(pcd)
            points[:, 1] = -points[:, 1]
            if self.drop_ego_points and not is_rsu:
                x0, x1, y0, y1 = EGO_CAR_BOX
                on_car = (points[:, 0] >= x0) & (points[:, 0] <= x1) & (points[:, 1] >= y0) & (points[:, 1] <= y1)
                points = points[~on_car]

        cameras = None
        if load_images:
            cameras = [cam for i in self.camera_indices(meta)
                       if (cam := self._load_camera(split, scenario, agent_id, timestamp, i, meta, lidar_pose))]
            cameras = cameras or None
        return AgentFrame(agent_id=int(agent_id), lidar_pose=lidar_pose, points=points, cameras=cameras,
                          boxes=boxes, box_ids=ids, box_classes=classes, is_infrastructure=is_rsu,
                          vehicle_pose=vehicle_pose, speed=0.0 if is_rsu else speed)

    @staticmethod
    def camera_indices(meta: dict) -> list[int]:
        """Camera numbers with a ``camera{i}`` entry in a frame YAML, ascending."""
        return sorted(int(m.group(1)) for k in meta if isinstance(k, str) and (m := _CAMERA_KEY.match(k)))

    def camera_calibration(self, yaml_path: Path, meta: dict, i: int, lidar_pose: np.ndarray
                           ) -> tuple[np.ndarray, np.ndarray]:
        """(intrinsic 3x3, cam_to_lidar 4x4 OpenCV camera -> our LiDAR frame) of ``camera{i}`` in a frame YAML."""
        key = f"camera{i}"
        calib = require_key(yaml_path, meta, key)
        intrinsic = pinhole_intrinsic(yaml_path, require_key(yaml_path, calib, "intrinsic", key), f"{key}.intrinsic")
        if calib.get("cords") is not None:
            cam_world = carla_pose(yaml_path, calib["cords"], f"{key}.cords")
            return intrinsic, np.linalg.inv(lidar_pose) @ cam_world @ CV_TO_BODY
        if calib.get("extrinsic") is not None:
            lidar_to_ue4 = rigid_transform(yaml_path, calib["extrinsic"], f"{key}.extrinsic")
            return intrinsic, _FLIP_Y @ np.linalg.inv(lidar_to_ue4) @ CV_TO_UE4
        raise DataFormatError(yaml_path, f"{key} has neither 'cords' nor 'extrinsic'")

    def _load_camera(self, split: str, scenario: str, agent_id: int, timestamp: int, i: int, meta: dict,
                     lidar_pose: np.ndarray) -> CameraView | None:
        image_path = self.frame_path(split, scenario, agent_id, timestamp, f"_camera{i}.png")
        if not present(image_path):
            return None  # some scenes lack camera files: the camera is absent
        ypath = self.frame_path(split, scenario, agent_id, timestamp, ".yaml")
        intrinsic, cam_to_lidar = self.camera_calibration(ypath, meta, i, lidar_pose)
        depth_path = self.frame_path(split, scenario, agent_id, timestamp, f"_camera{i}_depth.png")
        image = read_image(image_path, check_size=lambda hw: check_principal_point(image_path, ypath, f"camera{i}",
                                                                                   intrinsic, hw))
        depth = read_depth_png(depth_path) if present(depth_path) else None
        if depth is not None and depth.shape != image.shape[:2]:
            raise DataFormatError(depth_path, f"depth map {depth.shape} does not match image {image.shape[:2]}")
        return CameraView(name=f"camera{i}", image=image, intrinsic=intrinsic, cam_to_lidar=cam_to_lidar,
                          depth=depth)


class OPV2VWriter:
    """Writes typed frames in the OPV2V layout, readable by OpenCOOD-style loaders and by :class:`OPV2VReader`.

    Args:
        root: dataset root; frames go to ``<root>/<frame.split>/<frame.scenario>/<agent_id>/``.
        pcd_encoding: ``ascii`` (OPV2V's own) or ``binary`` (smaller, faster).
        intensity_field: ``rgb`` (Open3D / OPV2V: intensity in the red channel) or ``intensity``.

    Roadside units must have negative ids (the format knows them only by that). An agent without LiDAR gets no
    PCD, one without cameras no PNGs and no ``camera{i}`` keys. The YAML is written last, so a frame whose
    writing was interrupted is not listed by the reader.
    """

    def __init__(self, root: str | Path, *, pcd_encoding: str = "ascii", intensity_field: str = "rgb") -> None:
        if pcd_encoding not in ("ascii", "binary"):
            raise ValueError(f"pcd_encoding must be 'ascii' or 'binary', got {pcd_encoding!r}")
        if intensity_field not in ("rgb", "intensity"):
            raise ValueError(f"intensity_field must be 'rgb' or 'intensity', got {intensity_field!r}")
        self.root = Path(root)
        self.pcd_encoding = pcd_encoding
        self.intensity_field = intensity_field

    def write_protocol(self, split: str, scenario: str, data: dict) -> None:
        """Write ``<root>/<split>/<scenario>/data_protocol.yaml`` (simulator settings; no loader reads it)."""
        write_yaml(self.root / split / check_name(self.root / split, scenario, "scenario") / "data_protocol.yaml",
                   data)

    def write_frame(self, frame: ScenarioFrame) -> None:
        """Write every agent of ``frame``: PCD, camera PNGs (+ depth PNGs), then the YAML."""
        if frame.split not in SPLITS:
            raise ValueError(f"OPV2V split must be one of {SPLITS}, got {frame.split!r}")
        for agent in frame.agents.values():
            self._write_agent(frame, agent)

    def _write_agent(self, frame: ScenarioFrame, agent: AgentFrame) -> None:
        if agent.is_infrastructure != (agent.agent_id < 0):
            raise ValueError(f"agent {agent.agent_id}: OPV2V marks roadside units by a negative id, and only them")
        scenario = check_name(self.root / frame.split, frame.scenario, "scenario")
        folder = self.root / frame.split / scenario / str(agent.agent_id)
        stem = f"{frame.timestamp:06d}"
        pose = np.asarray(agent.lidar_pose, dtype=np.float64)
        if agent.points is not None:
            pts = np.array(agent.points, dtype=np.float32)[:, :4]
            pts[:, 1] = -pts[:, 1]
            write_pcd(folder / f"{stem}.pcd", pts, encoding=self.pcd_encoding, intensity_field=self.intensity_field)
        lidar6 = matrix_to_carla(pose)
        ego6 = matrix_to_carla(agent.vehicle_pose) if agent.vehicle_pose is not None else lidar6
        meta: dict = {"lidar_pose": lidar6.tolist(), "true_ego_pos": ego6.tolist(),
                      "predicted_ego_pos": ego6.tolist(), "ego_speed": float(agent.speed), "plan_trajectory": []}
        used: set[int] = set()
        for k, cam in enumerate(agent.cameras or []):
            m = _CAMERA_KEY.match(cam.name)
            i = int(m.group(1)) if m else k
            if i in used:
                raise ValueError(f"agent {agent.agent_id}: two cameras map to camera{i}")
            used.add(i)
            write_image(folder / f"{stem}_camera{i}.png", cam.image)
            if cam.depth is not None:
                write_depth_png(folder / f"{stem}_camera{i}_depth.png", cam.depth)
            cam_world = pose @ np.asarray(cam.cam_to_lidar, dtype=np.float64) @ np.linalg.inv(CV_TO_BODY)
            cords = matrix_to_carla(cam_world)
            extrinsic = np.linalg.inv(carla_matrix(cords)) @ carla_matrix(lidar6)
            meta[f"camera{i}"] = {"cords": cords.tolist(), "intrinsic": np.asarray(cam.intrinsic).tolist(),
                                  "extrinsic": extrinsic.tolist()}
        meta["vehicles"] = boxes_to_vehicles(agent.boxes, agent.box_ids, agent.box_classes, pose)
        write_yaml(folder / f"{stem}.yaml", meta)
