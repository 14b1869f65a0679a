"""DAIR-V2X-C (cooperative vehicle-infrastructure) reader and the layout shared with the writer
(:mod:`bm2cp.data.dair_writer`).

Layout (the DAIR-V2X-C cooperative release, Yu et al. CVPR 2022), every path relative to the dataset root::

    cooperative/data_info.json            records: vehicle_/infrastructure_ image_path and pointcloud_path,
                                          cooperative_label_path, system_error_offset {delta_x, delta_y}
    cooperative/label_world/<vid>.json    labels in the world frame, ``world_8_points`` (8 corners)
    vehicle-side/velodyne/<vid>.pcd, image/<vid>.jpg, label/lidar/<vid>.json,
        calib/{lidar_to_novatel (under "transform"), novatel_to_world, lidar_to_camera, camera_intrinsic}/<vid>.json
    infrastructure-side/velodyne/<iid>.pcd, image/<iid>.jpg, label/virtuallidar/<iid>.json,
        calib/{virtuallidar_to_world, virtuallidar_to_camera, camera_intrinsic}/<iid>.json
    train.json, val.json, test.json       lists of vehicle frame ids (splits train / validate / test)

Conventions chosen here:

- Agents: 0 = vehicle (the ego), 1 = infrastructure; one camera each, named ``front`` (DAIR camera frames are
  OpenCV's, so ``cam_to_lidar = inv(lidar_to_camera)``). Vehicle pose = novatel_to_world @ lidar_to_novatel;
  infrastructure pose = virtuallidar_to_world with ``system_error_offset`` added to x and y.
- Frames: timestamp = vehicle frame id as an int; scenario = the record's ``scenario`` (written by our
  writer) or else the vehicle frame id, so a real DAIR frame is a scenario of one timestamp.
- Boxes (default ``labels="cooperative"``): each world label is fitted from its 8 corners in the world frame
  (``corners_to_boxes``, upright in the world) and expressed in each agent's LiDAR frame; both agents get the
  same ids, so merging by id gives the cooperative GT. ``labels="single"`` reads each side's own labels
  (``3d_location``, ``3d_dimensions {h, w, l}``, ``rotation`` = yaw about z in the LiDAR frame). Only the
  classes Car / Van / Truck / Bus are kept.
- Ids: a label's ``id`` / ``track_id`` / ``token`` field when present (our writer writes ``id``), else its
  position in the label file (+ 1,000,000 for infrastructure single-side labels, which describe other
  objects' numbering).
- Intensity: DAIR stores 8-bit reflectivity as floats; ``read_pcd`` divides by 256 when the largest value
  exceeds 1 (see :func:`bm2cp.data.io.normalise_intensity`); the writer stores ``256 * intensity``.
- Splits: without any split file every frame is listed under ``train``.
- Checks (:mod:`bm2cp.data.dair_fields`): ids are integers or digit strings within int64; numbers are finite
  and within plausible bounds; rotations are orthonormal; paths stay inside the root; ``cam_D`` has the 5
  plumb_bob coefficients. A record of ``data_info.json`` that cannot be used, or a split id it lacks, is an
  error of the reader (``strict``): a frame is never dropped silently.
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import numpy as np

from bm2cp.data.dair_fields import (
    MAX_BOX_SIZE_M, MAX_COORD_M, MAX_YAW_RAD, describe, frame_id, number, object_id, read_intrinsic, record_frame_id,
    rotation_matrix,
)
from bm2cp.data.io import finite_array, read_image, read_json, read_pcd, require_key
from bm2cp.data.io.files import present
from bm2cp.data.types import VEHICLE_CLASSES, AgentFrame, CameraView, DatasetIndex, ScenarioFrame
from bm2cp.errors import DataFormatError
from bm2cp.geometry.boxes import boxes_to_corners, corners_to_boxes, transform_boxes
from bm2cp.geometry.poses import matrix_to_rotation_translation

VEH, INF = "vehicle-side", "infrastructure-side"
SPLIT_FILES = {"train": "train.json", "validate": "val.json", "test": "test.json"}
_CLASS_BY_LOWER = {c.lower(): c for c in VEHICLE_CLASSES}
_INFRA_ID_OFFSET = 1_000_000


def read_calib(path: Path) -> np.ndarray:
    """DAIR calibration JSON ``{rotation 3x3, translation 3x1}`` (optionally under ``transform``) -> 4x4."""
    data = read_json(path)
    if isinstance(data, dict) and "transform" in data:
        data = data["transform"]
    m = np.eye(4)
    m[:3, :3] = rotation_matrix(path, require_key(path, data, "rotation"), "rotation")
    m[:3, 3] = finite_array(path, require_key(path, data, "translation"), (3,), "translation", bound=MAX_COORD_M)
    return m


def calib_dict(matrix: np.ndarray) -> dict:
    rotation, translation = matrix_to_rotation_translation(matrix)
    return {"rotation": rotation, "translation": translation}


def _xyz(path: Path, obj: dict, key: str, names: tuple[str, str, str], where: str, *,
         bound: float) -> list[float]:
    d = require_key(path, obj, key, where)
    return [number(path, require_key(path, d, n, f"{where}.{key}"), f"{where}.{key}.{n}", bound=bound)
            for n in names]


def read_labels(path: Path, *, world: bool, id_offset: int = 0) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """A DAIR label file -> (M, 7) boxes (world frame if ``world`` else the side's LiDAR frame), ids, classes."""
    data = read_json(path)
    if not isinstance(data, list):
        raise DataFormatError(path, f"a label file must hold a list of objects, got {describe(data)}")
    rows, ids, classes, corner_sets, corner_rows, kept = [], [], [], [], [], []
    for k, obj in enumerate(data):
        where = f"object {k}"
        kind = require_key(path, obj, "type", where)
        if not isinstance(kind, str):
            raise DataFormatError(path, f"{where}.type must be a string, got {describe(kind)}")
        cls = _CLASS_BY_LOWER.get(kind.lower())
        if cls is None:
            continue
        if world and obj.get("world_8_points") is not None:
            corner_sets.append(finite_array(path, obj["world_8_points"], (8, 3), f"{where}.world_8_points",
                                             bound=MAX_COORD_M))
            corner_rows.append(len(rows))
            rows.append(np.zeros(7))
        else:
            x, y, z = _xyz(path, obj, "3d_location", ("x", "y", "z"), where, bound=MAX_COORD_M)
            l, w, h = _xyz(path, obj, "3d_dimensions", ("l", "w", "h"), where, bound=MAX_BOX_SIZE_M)
            yaw = finite_array(path, require_key(path, obj, "rotation", where), (1,), f"{where}.rotation",
                                bound=MAX_YAW_RAD)[0]
            rows.append(np.array([x, y, z, l, w, h, yaw]))
        ids.append(object_id(path, obj, k, id_offset, where))
        classes.append(cls)
        kept.append(k)
    boxes = np.stack(rows) if rows else np.zeros((0, 7))
    if corner_sets:
        boxes[corner_rows] = corners_to_boxes(np.stack(corner_sets))
    first_with: dict[int, int] = {}
    for k, i in zip(kept, ids):
        if first_with.setdefault(i, k) != k:  # agents' boxes are merged by id: one of the two would be lost
            raise DataFormatError(path, f"object {k} has the id {i} of object {first_with[i]}")
    for row, k in zip(boxes, kept):
        if not (row[3:6] > 0).all() or row[3:6].max() > MAX_BOX_SIZE_M:
            what = "world_8_points" if world and data[k].get("world_8_points") is not None else "3d_dimensions"
            raise DataFormatError(path, f"object {k}.{what}: box size l w h = {row[3]:g} {row[4]:g} {row[5]:g} m "
                                        f"is not within (0, {MAX_BOX_SIZE_M:g}] m")
    return boxes, np.asarray(ids, dtype=np.int64), classes


def labels_json(boxes: np.ndarray, ids: np.ndarray, classes: list[str], *, world: bool) -> list[dict]:
    b = np.asarray(boxes, dtype=np.float64).reshape(-1, 7)
    corners = boxes_to_corners(b) if world else None
    out = []
    for k in range(len(b)):
        obj = {"type": classes[k] if k < len(classes) else "Car",
               "3d_dimensions": {"h": float(b[k, 5]), "w": float(b[k, 4]), "l": float(b[k, 3])},
               "3d_location": {"x": float(b[k, 0]), "y": float(b[k, 1]), "z": float(b[k, 2])},
               "rotation": float(b[k, 6]), "id": int(ids[k])}
        if world:
            obj["world_8_points"] = corners[k].tolist()
        out.append(obj)
    return out


class DAIRReader:
    """Reads a DAIR-V2X-C folder into typed frames (conventions in the module docstring).

    Args:
        root: folder holding ``cooperative``, ``vehicle-side``, ``infrastructure-side`` and the split files.
        labels: ``cooperative`` (world labels for both agents) or ``single`` (each side's own labels).
        strict: a record of ``data_info.json`` that cannot be used, or a split id that no record has, raises
            DataFormatError here (training and evaluation never lose a frame silently). ``strict=False``
            (``check-dataset``) skips them; :meth:`problems` lists them all.
    """

    format = "dair"

    def __init__(self, root: str | Path, *, labels: str = "cooperative", strict: bool = True) -> None:
        if labels not in ("cooperative", "single"):
            raise ValueError(f"labels must be 'cooperative' or 'single', got {labels!r}")
        self.root = Path(root)
        self.labels = labels
        info_path = self.root / "cooperative" / "data_info.json"
        records = read_json(info_path)
        if not isinstance(records, list):
            raise DataFormatError(info_path, f"must hold a list of records, got {describe(records)}")
        self.record_problems: list[DataFormatError] = []
        self._records: dict[int, dict] = {}
        for k, rec in enumerate(records):
            try:
                fid = record_frame_id(info_path, k, rec)
                if fid in self._records:
                    raise DataFormatError(info_path, f"record {k}: vehicle frame {fid:06d} listed twice")
                self._records[fid] = rec
            except DataFormatError as exc:
                self.record_problems.append(exc)
        self._splits = self._read_splits()
        problems = self.problems()
        if strict and problems:
            more = f" ({len(problems) - 1} more; bm2cp check-dataset lists them all)" if len(problems) > 1 else ""
            raise DataFormatError(problems[0].path, problems[0].problem + more)

    # ------------------------------------------------------------------------------------------- listing
    def _read_splits(self) -> dict[str, list[int]]:
        found = {}
        for split, name in SPLIT_FILES.items():
            path = self.root / name
            if path.is_file():
                ids = read_json(path)
                if not isinstance(ids, list):
                    raise DataFormatError(path, f"a split file must hold a list of vehicle frame ids, got "
                                                f"{describe(ids)}")
                found[split] = [frame_id(path, value, f"item {j}") for j, value in enumerate(ids)]
        return found or {"train": sorted(self._records)}

    def _split_ids(self) -> dict[str, list[int]]:
        return {split: list(ids) for split, ids in self._splits.items()}

    def problems(self) -> list[DataFormatError]:
        """Unusable records of ``data_info.json``, then one problem per split file listing ids no record has,
        then one per split file that lists a frame twice or lists frames of an earlier split (train, validate,
        test in that order): a frame both trained and evaluated on makes the evaluation say nothing."""
        found = list(self.record_problems)
        for split, ids in self.missing_split_ids().items():
            if ids:
                found.append(DataFormatError(self.root / SPLIT_FILES[split],
                                             f"{len(ids)} frame id(s) of split {split} are not in "
                                             f"cooperative/data_info.json (first {ids[0]:06d})"))
        earlier: dict[int, str] = {}
        for split, ids in self._splits.items():
            path = self.root / SPLIT_FILES[split]
            twice = sorted(i for i, n in Counter(ids).items() if n > 1)
            if twice:
                found.append(DataFormatError(path, f"{len(twice)} frame id(s) listed twice in split {split} "
                                                   f"(first {twice[0]:06d})"))
            shared = sorted(set(ids) & set(earlier))
            if shared:
                others = " and ".join(f"{o} ({SPLIT_FILES[o]})" for o in sorted({earlier[i] for i in shared}))
                found.append(DataFormatError(path, f"{len(shared)} frame id(s) of split {split} are also in split "
                                                   f"{others} (first {shared[0]:06d}): a frame belongs to one "
                                                   "split"))
            for i in ids:
                earlier.setdefault(i, split)
        return found

    def scenario_of(self, frame_id: int) -> str:
        rec = self._records[frame_id]
        return str(rec.get("scenario") or f"{frame_id:06d}")

    def index(self) -> DatasetIndex:
        """Splits -> scenarios -> vehicle frame ids (with ``strict=False``, the ids :meth:`problems` names are
        left out)."""
        timestamps: dict[str, dict[str, list[int]]] = {}
        agents: dict[str, list[int]] = {}
        for split, ids in self._splits.items():
            timestamps[split] = {}
            for fid in sorted(set(ids) & set(self._records)):
                scenario = self.scenario_of(fid)
                timestamps[split].setdefault(scenario, []).append(fid)
                agents[scenario] = [0, 1]
        return DatasetIndex(root=str(self.root), format=self.format, timestamps=timestamps, agents=agents)

    def missing_split_ids(self) -> dict[str, list[int]]:
        return {s: sorted(set(ids) - set(self._records)) for s, ids in self._splits.items()}

    # ------------------------------------------------------------------------------------------- loading
    def frame_paths(self, frame_id: int) -> dict[str, Path]:
        """Every file of one cooperative frame by role (``veh_pcd``, ``inf_to_world``, ``coop_label``, ...)."""
        rec = self._records.get(int(frame_id))
        if rec is None:
            raise DataFormatError(self.root / "cooperative" / "data_info.json",
                                  f"no cooperative frame with vehicle id {int(frame_id):06d}")
        vid = Path(rec["vehicle_pointcloud_path"]).stem
        iid = Path(rec["infrastructure_pointcloud_path"]).stem
        v, i = self.root / VEH, self.root / INF
        return {
            "veh_pcd": self.root / rec["vehicle_pointcloud_path"],
            "inf_pcd": self.root / rec["infrastructure_pointcloud_path"],
            "veh_image": self.root / str(rec.get("vehicle_image_path") or f"{VEH}/image/{vid}.jpg"),
            "inf_image": self.root / str(rec.get("infrastructure_image_path") or f"{INF}/image/{iid}.jpg"),
            "coop_label": self.root / rec["cooperative_label_path"],
            "veh_label": v / "label" / "lidar" / f"{vid}.json",
            "inf_label": i / "label" / "virtuallidar" / f"{iid}.json",
            "veh_novatel_to_world": v / "calib" / "novatel_to_world" / f"{vid}.json",
            "veh_lidar_to_novatel": v / "calib" / "lidar_to_novatel" / f"{vid}.json",
            "veh_intrinsic": v / "calib" / "camera_intrinsic" / f"{vid}.json",
            "veh_lidar_to_camera": v / "calib" / "lidar_to_camera" / f"{vid}.json",
            "inf_to_world": i / "calib" / "virtuallidar_to_world" / f"{iid}.json",
            "inf_intrinsic": i / "calib" / "camera_intrinsic" / f"{iid}.json",
            "inf_lidar_to_camera": i / "calib" / "virtuallidar_to_camera" / f"{iid}.json",
        }

    def poses(self, frame_id: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(vehicle LiDAR pose, vehicle novatel pose, infrastructure LiDAR pose with the system error offset)."""
        p = self.frame_paths(frame_id)
        novatel = read_calib(p["veh_novatel_to_world"])
        veh_pose = novatel @ read_calib(p["veh_lidar_to_novatel"])
        inf_pose = read_calib(p["inf_to_world"])
        offset = self._records[int(frame_id)].get("system_error_offset") or {}  # checked when listed
        inf_pose[0, 3] += float(offset.get("delta_x") or 0.0)
        inf_pose[1, 3] += float(offset.get("delta_y") or 0.0)
        return veh_pose, novatel, inf_pose

    def load_camera(self, image_path: Path, intrinsic_path: Path, lidar_to_camera_path: Path) -> CameraView:
        """The ``front`` camera of one side: image, ``cam_K`` (``cam_D`` kept as distortion), camera -> LiDAR;
        intrinsics that are not for the image's size are an error of the intrinsic file."""
        intrinsic = read_intrinsic(intrinsic_path)
        cam_to_lidar = np.linalg.inv(read_calib(lidar_to_camera_path))
        image = read_image(image_path)
        intrinsic.check_image(intrinsic_path, image.shape)
        return CameraView(name="front", image=image, intrinsic=intrinsic.matrix, cam_to_lidar=cam_to_lidar,
                          distortion=intrinsic.distortion)

    def load(self, split: str, scenario: str, timestamp: int, *, load_points: bool = True,
             load_images: bool = True) -> ScenarioFrame:
        """The vehicle (id 0) and infrastructure (id 1) frames of cooperative frame ``timestamp``; a missing
        point cloud or image gives ``points=None`` / ``cameras=None``."""
        p = self.frame_paths(timestamp)
        veh_pose, novatel, inf_pose = self.poses(timestamp)
        if self.labels == "cooperative":
            world, ids, classes = read_labels(p["coop_label"], world=True)
            boxes = {"veh": (transform_boxes(world, np.linalg.inv(veh_pose)), ids, classes),
                     "inf": (transform_boxes(world, np.linalg.inv(inf_pose)), ids.copy(), list(classes))}
        else:
            boxes = {"veh": read_labels(p["veh_label"], world=False),
                     "inf": read_labels(p["inf_label"], world=False, id_offset=_INFRA_ID_OFFSET)}
        agents = {}
        for agent_id, side, pose in ((0, "veh", veh_pose), (1, "inf", inf_pose)):
            # present, not is_file: a folder or FIFO where a sweep or image should be is an error, not "absent"
            points = read_pcd(p[f"{side}_pcd"]) if load_points and present(p[f"{side}_pcd"]) else None
            cameras = None
            if load_images and present(p[f"{side}_image"]):
                cameras = [self.load_camera(p[f"{side}_image"], p[f"{side}_intrinsic"], p[f"{side}_lidar_to_camera"])]
            b, ids, classes = boxes[side]
            agents[agent_id] = AgentFrame(agent_id=agent_id, lidar_pose=pose, points=points, cameras=cameras,
                                          boxes=b, box_ids=ids, box_classes=list(classes),
                                          is_infrastructure=agent_id == 1,
                                          vehicle_pose=novatel if agent_id == 0 else None)
        return ScenarioFrame(scenario=scenario, timestamp=int(timestamp), agents=agents, split=split)
