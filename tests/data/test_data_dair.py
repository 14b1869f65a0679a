"""DAIR-V2X-C reader/writer: typed round trips, a hand-written frame in the real layout, bad inputs."""

from __future__ import annotations

import json

import numpy as np
import pytest

from bm2cp.data.dair import DAIRReader
from bm2cp.data.dair_writer import DAIRWriter
from bm2cp.data.datasets import detect_format, open_dataset
from bm2cp.data.io import read_json, read_pcd, write_image
from bm2cp.data.opv2v import OPV2VReader
from bm2cp.data.types import AgentFrame, CameraView, ScenarioFrame
from bm2cp.errors import DataFormatError
from bm2cp.geometry.boxes import transform_boxes
from bm2cp.geometry.poses import pose_from_xyz_yaw

CV = np.array([[0.0, 0, 1], [-1, 0, 0], [0, -1, 0]])


def _camera(shift: float) -> CameraView:
    c2l = np.eye(4)
    c2l[:3, :3] = CV
    c2l[:3, 3] = [shift, 0.1, -0.2]
    yy, xx = np.mgrid[0:12, 0:16]
    img = np.stack([xx * 16, yy * 20, np.full_like(xx, 99)], -1).astype(np.uint8)
    return CameraView(name="front", image=img, intrinsic=np.array([[20.0, 0, 8], [0, 21, 6], [0, 0, 1]]),
                      cam_to_lidar=c2l, distortion=np.array([0.1, -0.01, 0.0, 0.0, 0.0]))


def _frame(scenario: str, t: int, split: str, rng, *, infra_lidar: bool = True) -> ScenarioFrame:
    veh_pose, inf_pose = pose_from_xyz_yaw(100, 50, 1.9, 0.4), pose_from_xyz_yaw(130, 40, 5.5, 2.0)
    world = np.column_stack([rng.uniform(90, 140, (4, 2)), rng.uniform(0, 1, 4), rng.uniform(3.6, 5, 4),
                             rng.uniform(1.6, 2.0, 4), rng.uniform(1.4, 2, 4), rng.uniform(-3.1, 3.1, 4)])
    ids = np.array([4, 8, 15, 16])
    pts = rng.uniform([-40, -40, -2, 0], [40, 40, 1, 1], size=(100, 4)).astype(np.float32)
    veh = AgentFrame(agent_id=0, lidar_pose=veh_pose, points=pts, cameras=[_camera(1.0)],
                     boxes=transform_boxes(world[:3], np.linalg.inv(veh_pose)), box_ids=ids[:3],
                     box_classes=["Car", "Van", "Bus"], vehicle_pose=pose_from_xyz_yaw(100, 50, 0.3, 0.4))
    inf = AgentFrame(agent_id=1, lidar_pose=inf_pose, points=pts[:40] if infra_lidar else None,
                     cameras=[_camera(0.0)], boxes=transform_boxes(world[1:], np.linalg.inv(inf_pose)),
                     box_ids=ids[1:], box_classes=["Van", "Bus", "Truck"], is_infrastructure=True)
    return ScenarioFrame(scenario=scenario, timestamp=t, agents={0: veh, 1: inf}, split=split)


def test_dair_round_trip(tmp_path):
    rng = np.random.default_rng(5)
    frames = [_frame("s1", 5, "train", rng), _frame("s1", 6, "test", rng, infra_lidar=False),
              _frame("s2", 5, "validate", rng)]
    with DAIRWriter(tmp_path) as writer:
        fids = [writer.write_frame(f) for f in frames]
    assert fids == [5, 6, 7]  # the second scenario's timestamp 5 is taken: next free id
    assert detect_format(tmp_path) == "dair" and isinstance(open_dataset(tmp_path), DAIRReader)
    assert read_json(tmp_path / "val.json") == ["000007"]
    raw = read_pcd(tmp_path / "vehicle-side" / "velodyne" / "000005.pcd")
    np.testing.assert_allclose(raw[:, 3], frames[0].agents[0].points[:, 3], atol=1e-6)  # /256 rule applied
    header = (tmp_path / "vehicle-side" / "velodyne" / "000005.pcd").read_bytes()[:400]
    assert b"DATA binary" in header

    reader = DAIRReader(tmp_path)
    index = reader.index()
    assert index.timestamps == {"train": {"s1": [5]}, "validate": {"s2": [7]}, "test": {"s1": [6]}}
    for fid, ref in zip(fids, frames):
        back = reader.load(ref.split, ref.scenario, fid)
        assert back.agent_ids == [0, 1]
        merged = {}
        for agent in ref.agents.values():  # cooperative labels: the union of both agents' boxes, by id
            for b, i, c in zip(transform_boxes(agent.boxes, agent.lidar_pose), agent.box_ids, agent.box_classes):
                merged.setdefault(int(i), (b, c))
        for aid, agent in ref.agents.items():
            got = back.agents[aid]
            np.testing.assert_allclose(got.lidar_pose, agent.lidar_pose, atol=1e-9)
            assert got.is_infrastructure == (aid == 1)
            np.testing.assert_array_equal(got.box_ids, sorted(merged))
            want = transform_boxes(np.stack([merged[i][0] for i in sorted(merged)]), np.linalg.inv(agent.lidar_pose))
            np.testing.assert_allclose(got.boxes, want, atol=1e-9)
            assert got.box_classes == [merged[i][1] for i in sorted(merged)]
            if agent.points is None:
                assert got.points is None
            else:
                np.testing.assert_allclose(got.points, agent.points, atol=1e-6)
            cam, ref_cam = got.cameras[0], agent.cameras[0]
            np.testing.assert_allclose(cam.intrinsic, ref_cam.intrinsic)
            np.testing.assert_allclose(cam.cam_to_lidar, ref_cam.cam_to_lidar, atol=1e-9)
            np.testing.assert_allclose(cam.distortion, ref_cam.distortion)
            assert cam.image.shape == ref_cam.image.shape
            assert np.abs(cam.image.astype(int) - ref_cam.image).mean() < 4  # JPEG
        np.testing.assert_allclose(back.agents[0].vehicle_pose, ref.agents[0].vehicle_pose, atol=1e-9)

    single = DAIRReader(tmp_path, labels="single").load("train", "s1", 5)
    for aid in (0, 1):
        np.testing.assert_allclose(single.agents[aid].boxes, frames[0].agents[aid].boxes, atol=1e-9)
        np.testing.assert_array_equal(single.agents[aid].box_ids, frames[0].agents[aid].box_ids)

    # A second writer appends, and rewriting the same (scenario, timestamp) reuses its id.
    with DAIRWriter(tmp_path) as writer:
        assert writer.write_frame(_frame("s2", 5, "validate", rng)) == 7
        assert writer.write_frame(_frame("s3", 0, "train", rng)) == 0
    assert DAIRReader(tmp_path).index().timestamps["train"] == {"s3": [0], "s1": [5]}


def _calib(path, rotation, translation, nested=False):
    path.parent.mkdir(parents=True, exist_ok=True)
    data = {"rotation": rotation, "translation": translation}
    path.write_text(json.dumps({"transform": data} if nested else data))


def _real_layout(root):
    """One DAIR-V2X-C frame written by hand like the released files (unordered world_8_points, 0..255 PCD)."""
    eye = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    v, i = root / "vehicle-side", root / "infrastructure-side"
    _calib(v / "calib" / "lidar_to_novatel" / "015344.json", eye, [[1.0], [0.0], [1.5]], nested=True)
    _calib(v / "calib" / "novatel_to_world" / "015344.json", eye, [[9.0], [0.0], [0.0]])
    _calib(v / "calib" / "lidar_to_camera" / "015344.json", np.linalg.inv(CV).tolist(), [[0.0], [0.0], [0.0]])
    (v / "calib" / "camera_intrinsic").mkdir(parents=True)
    (v / "calib" / "camera_intrinsic" / "015344.json").write_text(json.dumps(
        {"cam_K": [1000.0, 0, 960, 0, 1000.0, 540, 0, 0, 1], "cam_D": [0, 0, 0, 0, 0]}))
    _calib(i / "calib" / "virtuallidar_to_world" / "000009.json", [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
           [[30.0], [5.0], [6.0]])
    (v / "velodyne").mkdir(parents=True)
    header = ("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\n"
              "TYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA binary\n")
    pts = np.array([[5, 1, 0, 128], [np.nan, np.nan, np.nan, 0], [7, -1, 0.5, 255]], np.float32)
    (v / "velodyne" / "015344.pcd").write_bytes(header.encode() + pts.tobytes())
    write_image(v / "image" / "015344.jpg", np.full((1080, 1920, 3), 128, np.uint8))  # DAIR's size, as cam_K
    # A 4 x 2 x 1.5 m car centred at world (20, 3, 1), heading +x, corners listed in DAIR's own (other) order.
    cx, cy, cz, hl, hw, hh = 20.0, 3.0, 1.0, 2.0, 1.0, 0.75
    corners = [[cx + sx * hl, cy + sy * hw, cz + sz * hh] for sz in (-1, 1) for sx, sy in
               ((1, -1), (1, 1), (-1, 1), (-1, -1))]
    corners = [corners[k] for k in (6, 0, 3, 5, 1, 7, 2, 4)]
    (root / "cooperative" / "label_world").mkdir(parents=True)
    (root / "cooperative" / "label_world" / "015344.json").write_text(json.dumps([
        {"type": "Car", "world_8_points": corners, "3d_dimensions": {"h": 1.5, "w": 2.0, "l": 4.0}},
        {"type": "Pedestrian", "world_8_points": corners},
        {"type": "truck", "3d_location": {"x": "40.0", "y": "0.0", "z": "1.5"},
         "3d_dimensions": {"h": 3.0, "w": 2.5, "l": 10.0}, "rotation": 0.5}]))
    (root / "cooperative" / "data_info.json").write_text(json.dumps([{
        "infrastructure_image_path": "infrastructure-side/image/000009.jpg",
        "infrastructure_pointcloud_path": "infrastructure-side/velodyne/000009.pcd",
        "vehicle_image_path": "vehicle-side/image/015344.jpg",
        "vehicle_pointcloud_path": "vehicle-side/velodyne/015344.pcd",
        "cooperative_label_path": "cooperative/label_world/015344.json",
        "system_error_offset": {"delta_x": 1.0, "delta_y": -2.0}}]))
    (root / "train.json").write_text(json.dumps(["015344"]))
    (root / "val.json").write_text(json.dumps([]))


def test_hand_written_dair_frame(tmp_path):
    _real_layout(tmp_path)
    reader = DAIRReader(tmp_path)
    assert reader.index().timestamps == {"train": {"015344": [15344]}, "validate": {}}
    frame = reader.load("train", "015344", 15344)
    veh, inf = frame.agents[0], frame.agents[1]
    np.testing.assert_allclose(veh.lidar_pose[:3, 3], [10.0, 0.0, 1.5])  # novatel_to_world o lidar_to_novatel
    np.testing.assert_allclose(inf.lidar_pose[:3, 3], [31.0, 3.0, 6.0])  # + system_error_offset on x, y
    # car: world (20, 3, 1) -> vehicle LiDAR (10, 3, -0.5); truck (40, 0, 1.5) yaw 0.5 -> (30, 0, 0)
    np.testing.assert_allclose(veh.boxes, [[10, 3, -0.5, 4, 2, 1.5, 0.0], [30, 0, 0, 10, 2.5, 3, 0.5]], atol=1e-9)
    np.testing.assert_array_equal(veh.box_ids, [0, 2])  # label order; the pedestrian is not a vehicle class
    assert veh.box_classes == ["Car", "Truck"]
    # infrastructure LiDAR yawed +90 deg at (31, 3): the car is 11 m behind it along world x -> (0, 11)
    np.testing.assert_allclose(inf.boxes[0], [0.0, 11.0, -5.0, 4, 2, 1.5, -np.pi / 2], atol=1e-9)
    np.testing.assert_allclose(veh.points, [[5, 1, 0, 0.5], [7, -1, 0.5, 255 / 256]])  # NaN dropped, /256
    assert inf.points is None and inf.cameras is None  # its files are absent
    cam = veh.cameras[0]
    np.testing.assert_allclose(cam.cam_to_lidar[:3, :3], CV)
    assert cam.image.shape == (1080, 1920, 3) and cam.intrinsic[1, 2] == 540


@pytest.mark.parametrize("target,content,words", [
    ("cooperative/data_info.json", "{not json", "bad JSON"),
    ("cooperative/data_info.json", '{"a": 1}', "list of records"),
    ("vehicle-side/calib/novatel_to_world/015344.json", '{"rotation": [[1, 0], [0, 1]], "translation": [0, 0, 0]}',
     "shape"),
    ("vehicle-side/calib/novatel_to_world/015344.json", '{"translation": [0, 0, 0]}', "missing key 'rotation'"),
    ("vehicle-side/calib/lidar_to_novatel/015344.json",
     '{"transform": {"rotation": [[2, 0, 0], [0, 1, 0], [0, 0, 1]], "translation": [0, 0, 0]}}', "rotation matrix"),
    ("infrastructure-side/calib/virtuallidar_to_world/000009.json",
     '{"rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "translation": [NaN, 0, 0]}', "non-finite"),
    ("vehicle-side/calib/camera_intrinsic/015344.json", '{"cam_K": [1, 0, 0, 0, 1, 0]}', "shape"),
    ("cooperative/label_world/015344.json", '[{"type": "Car", "world_8_points": [[0, 0, 0]]}]', "shape"),
    ("cooperative/label_world/015344.json", '[{"world_8_points": []}]', "missing key 'type'"),
    ("train.json", '["015344", "x"]', "item 1 must be a non-negative integer or a string of digits, got 'x'"),
])
def test_bad_dair_files(tmp_path, target, content, words):
    _real_layout(tmp_path)
    (tmp_path / target).write_text(content)
    with pytest.raises(DataFormatError) as info:
        DAIRReader(tmp_path).index()
        DAIRReader(tmp_path).load("train", "015344", 15344)
    assert info.value.path == tmp_path / target
    assert words in info.value.problem, info.value.problem


def test_bad_records_are_errors_or_listed(tmp_path):
    _real_layout(tmp_path)
    info = tmp_path / "cooperative" / "data_info.json"
    records = read_json(info) + [{"vehicle_pointcloud_path": "vehicle-side/velodyne/abc.pcd"}]
    info.write_text(json.dumps(records))
    with pytest.raises(DataFormatError, match="missing key 'infrastructure_pointcloud_path' in record 1") as exc:
        DAIRReader(tmp_path)  # strict (training, evaluation): never a frame dropped silently
    assert exc.value.path == info
    reader = DAIRReader(tmp_path, strict=False)  # check-dataset: skipped and listed
    assert len(reader.record_problems) == 1 and "missing key" in reader.record_problems[0].problem
    assert reader.index().timestamps["train"] == {"015344": [15344]}
    with pytest.raises(DataFormatError, match="no cooperative frame"):
        reader.load("train", "x", 1)


def test_writer_needs_one_vehicle_and_one_infrastructure(tmp_path):
    frame = _frame("s", 0, "train", np.random.default_rng(0))
    frame.agents[1].is_infrastructure = False
    with pytest.raises(ValueError, match="one vehicle and one infrastructure"):
        DAIRWriter(tmp_path).write_frame(frame)


def test_open_dataset_detection(tmp_path):
    with pytest.raises(DataFormatError, match="neither"):
        open_dataset(tmp_path)
    (tmp_path / "test").mkdir()
    assert isinstance(open_dataset(tmp_path), OPV2VReader)
    with pytest.raises(DataFormatError, match="not found"):
        detect_format(tmp_path / "missing")
