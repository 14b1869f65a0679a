"""DAIR-V2X-C writer: typed frames (one vehicle and one infrastructure agent) -> the layout and conventions of
:mod:`bm2cp.data.dair`, so that :class:`~bm2cp.data.dair.DAIRReader` reads back what was written."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from bm2cp.data.dair import INF, SPLIT_FILES, VEH, DAIRReader, calib_dict, labels_json
from bm2cp.data.io import write_image, write_json, write_pcd
from bm2cp.data.names import check_name
from bm2cp.data.types import AgentFrame, ScenarioFrame
from bm2cp.geometry.boxes import transform_boxes


class DAIRWriter:
    """Writes typed frames (one vehicle agent and one infrastructure agent each) in the DAIR-V2X-C layout.

    Frame id: the frame's timestamp when that id is free, else the next free number; ``write_frame`` returns
    it, and rewriting the same (scenario, timestamp) reuses it. ``data_info.json`` files and split files are
    written by :meth:`close` (also on leaving a ``with`` block); records already in ``root`` are kept, so
    a writer can add frames to an existing folder. Cooperative labels are the union of the agents' boxes by id
    (the first agent's box wins), in the world frame with ``world_8_points``.
    """

    def __init__(self, root: str | Path) -> None:
        self.root = Path(root)
        self._records: dict[int, dict] = {}
        self._splits: dict[str, set[int]] = {s: set() for s in SPLIT_FILES}
        info = self.root / "cooperative" / "data_info.json"
        if info.is_file():
            existing = DAIRReader(self.root)
            self._records = dict(existing._records)
            for split, ids in existing._split_ids().items():
                self._splits[split] |= set(ids)

    def __enter__(self) -> "DAIRWriter":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _frame_id(self, frame: ScenarioFrame) -> int:
        for fid, rec in self._records.items():
            if rec.get("scenario") == frame.scenario and rec.get("timestamp") == frame.timestamp:
                return fid
        if frame.timestamp >= 0 and frame.timestamp not in self._records:
            return int(frame.timestamp)
        return max(self._records, default=-1) + 1

    def write_frame(self, frame: ScenarioFrame) -> int:
        """Write one cooperative frame; returns its vehicle frame id."""
        if frame.split not in SPLIT_FILES:
            raise ValueError(f"split must be one of {tuple(SPLIT_FILES)}, got {frame.split!r}")
        vehicles = [a for a in frame.agents.values() if not a.is_infrastructure]
        infras = [a for a in frame.agents.values() if a.is_infrastructure]
        if len(vehicles) != 1 or len(infras) != 1:
            raise ValueError(f"DAIR-V2X-C frames hold one vehicle and one infrastructure agent, got "
                             f"{len(vehicles)} and {len(infras)}")
        veh, inf = vehicles[0], infras[0]
        fid = self._frame_id(frame)
        name = f"{fid:06d}"
        paths = {}
        for side, agent, lidar_name in ((VEH, veh, "lidar"), (INF, inf, "virtuallidar")):
            paths[side] = self._write_side(side, agent, name, lidar_name)
        vcal = self.root / VEH / "calib"
        novatel = veh.vehicle_pose if veh.vehicle_pose is not None else veh.lidar_pose
        write_json(vcal / "novatel_to_world" / f"{name}.json", calib_dict(novatel))
        write_json(vcal / "lidar_to_novatel" / f"{name}.json",
                   {"transform": calib_dict(np.linalg.inv(novatel) @ veh.lidar_pose)})
        write_json(self.root / INF / "calib" / "virtuallidar_to_world" / f"{name}.json", calib_dict(inf.lidar_pose))

        merged: dict[int, tuple[np.ndarray, str]] = {}
        for agent in (veh, inf):
            world = transform_boxes(agent.boxes, agent.lidar_pose)
            for k, bid in enumerate(np.asarray(agent.box_ids).tolist()):
                cls = agent.box_classes[k] if k < len(agent.box_classes) else "Car"
                merged.setdefault(int(bid), (world[k], cls))
        ids = np.array(sorted(merged), dtype=np.int64)
        boxes = np.stack([merged[i][0] for i in ids]) if len(ids) else np.zeros((0, 7))
        label_rel = f"cooperative/label_world/{name}.json"
        write_json(self.root / label_rel, labels_json(boxes, ids, [merged[i][1] for i in ids], world=True))

        self._records[fid] = {
            "vehicle_image_path": paths[VEH][0], "vehicle_pointcloud_path": paths[VEH][1],
            "infrastructure_image_path": paths[INF][0], "infrastructure_pointcloud_path": paths[INF][1],
            "cooperative_label_path": label_rel, "system_error_offset": {"delta_x": 0.0, "delta_y": 0.0},
            "scenario": check_name(self.root, frame.scenario, "scenario"), "timestamp": int(frame.timestamp)}
        for ids_ in self._splits.values():
            ids_.discard(fid)
        self._splits[frame.split].add(fid)
        return fid

    def _write_side(self, side: str, agent: AgentFrame, name: str, lidar_name: str) -> tuple[str, str]:
        base = self.root / side
        pcd_rel, image_rel = f"{side}/velodyne/{name}.pcd", f"{side}/image/{name}.jpg"
        if agent.points is not None:
            write_pcd(self.root / pcd_rel, agent.points, encoding="binary", intensity_field="intensity",
                      intensity_scale=256.0)
        if agent.cameras:
            if len(agent.cameras) > 1:
                raise ValueError(f"DAIR-V2X-C has one camera per agent, agent {agent.agent_id} has "
                                 f"{len(agent.cameras)}")
            cam = agent.cameras[0]
            write_image(self.root / image_rel, cam.image)
            dist = cam.distortion if cam.distortion is not None else np.zeros(5)
            write_json(base / "calib" / "camera_intrinsic" / f"{name}.json",
                       {"cam_K": np.asarray(cam.intrinsic).reshape(-1).tolist(),
                        "cam_D": np.asarray(dist).reshape(-1).tolist()})
            to_cam = "lidar_to_camera" if side == VEH else "virtuallidar_to_camera"
            write_json(base / "calib" / to_cam / f"{name}.json", calib_dict(np.linalg.inv(cam.cam_to_lidar)))
        write_json(base / "label" / lidar_name / f"{name}.json",
                   labels_json(agent.boxes, agent.box_ids, agent.box_classes, world=False))
        return image_rel, pcd_rel

    def close(self) -> None:
        """Write ``data_info.json`` (cooperative and both sides) and the split files."""
        fids = sorted(self._records)
        write_json(self.root / "cooperative" / "data_info.json", [self._records[f] for f in fids])
        for side, to_cam, lidar_name in ((VEH, "lidar_to_camera", "lidar"), (INF, "virtuallidar_to_camera",
                                                                             "virtuallidar")):
            prefix = "vehicle" if side == VEH else "infrastructure"
            rows = []
            for f in fids:
                n = Path(self._records[f][f"{prefix}_pointcloud_path"]).stem
                rows.append({"frame_id": n, "image_path": f"image/{n}.jpg", "pointcloud_path": f"velodyne/{n}.pcd",
                             "calib_camera_intrinsic_path": f"calib/camera_intrinsic/{n}.json",
                             f"calib_{to_cam}_path": f"calib/{to_cam}/{n}.json",
                             "label_lidar_std_path": f"label/{lidar_name}/{n}.json"})
            write_json(self.root / side / "data_info.json", rows)
        for split, name in SPLIT_FILES.items():
            write_json(self.root / name, [f"{f:06d}" for f in sorted(self._splits[split])])
