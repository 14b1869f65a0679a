"""OPV2V reader/writer: typed round trips, a hand-written OpenCDA-style frame, pose conventions, bad inputs."""

from __future__ import annotations

import numpy as np
import pytest

from bm2cp.data.io import read_yaml, write_image, write_pcd
from bm2cp.data.opv2v import CV_TO_BODY, OPV2VReader, OPV2VWriter, sort_agent_folders
from bm2cp.data.types import AgentFrame, CameraView, ScenarioFrame
from bm2cp.errors import DataFormatError
from bm2cp.geometry.poses import carla_to_matrix

SCEN = "2021_08_16_22_26_54"


def _rot(roll: float, pitch: float, yaw: float) -> np.ndarray:
    cr, sr, cp, sp, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def _pose(xyz, rpy) -> np.ndarray:
    m = np.eye(4)
    m[:3, :3] = _rot(*rpy)
    m[:3, 3] = xyz
    return m


def _camera(k: int, rng) -> CameraView:
    c2l = np.eye(4)
    c2l[:3, :3] = _rot(0.01 * k, 0.05, k * np.pi / 2) @ CV_TO_BODY[:3, :3]
    c2l[:3, 3] = [0.3 * k, -0.1, 0.4]
    yy, xx = np.mgrid[0:6, 0:8]
    img = np.stack([xx * 30, yy * 40, np.full_like(xx, 10 * k)], -1).astype(np.uint8)
    depth = rng.uniform(1, 60, (6, 8)).astype(np.float32)
    return CameraView(name=f"camera{k}", image=img, intrinsic=np.array([[7.0, 0, 4], [0, 7.0, 3], [0, 0, 1]]),
                      cam_to_lidar=c2l, depth=depth)


def _agent(aid: int, rng, *, lidar: bool = True, cameras: int = 4) -> AgentFrame:
    pts = rng.uniform([3, -30, -2, 0], [40, 30, 1, 1], size=(300, 4)).astype(np.float32)
    boxes = np.column_stack([rng.uniform(-40, 40, (5, 2)), rng.uniform(-1, 0, 5), rng.uniform(3.5, 5, 5),
                             rng.uniform(1.6, 2.2, 5), rng.uniform(1.4, 2, 5), rng.uniform(-3.1, 3.1, 5)])
    return AgentFrame(agent_id=aid, lidar_pose=_pose([100 + aid, -20, 1.9], [0.02, -0.03, 0.4 * aid]),
                      points=pts if lidar else None,
                      cameras=[_camera(k, rng) for k in range(cameras)] or None,
                      boxes=boxes, box_ids=np.arange(5, dtype=np.int64) + 10 * abs(aid),
                      box_classes=["Car", "Van", "Truck", "Bus", "Car"], is_infrastructure=aid < 0,
                      vehicle_pose=_pose([100 + aid, -20, 0.3], [0.02, -0.03, 0.4 * aid]) if aid >= 0 else None,
                      speed=0.0 if aid < 0 else 23.5)


@pytest.mark.parametrize("encoding,field", [("ascii", "rgb"), ("binary", "intensity"), ("ascii", "intensity"),
                                            ("binary", "rgb")])
def test_opv2v_round_trip(tmp_path, encoding, field):
    rng = np.random.default_rng(3)
    agents = {12: _agent(12, rng), 3: _agent(3, rng, lidar=False, cameras=0), -1: _agent(-1, rng, cameras=1)}
    frame = ScenarioFrame(scenario=SCEN, timestamp=69, agents=agents, split="validate")
    writer = OPV2VWriter(tmp_path, pcd_encoding=encoding, intensity_field=field)
    writer.write_frame(frame)
    writer.write_protocol("validate", SCEN, {"world": {"seed": 3}, "sensors": ("lidar", "camera")})
    assert read_yaml(tmp_path / "validate" / SCEN / "data_protocol.yaml")["sensors"] == ["lidar", "camera"]

    reader = OPV2VReader(tmp_path)
    index = reader.index()
    assert index.format == "opv2v" and index.timestamps == {"validate": {SCEN: [69]}}
    assert index.agents[SCEN] == [12, 3, -1]  # vehicles by folder name, roadside units last
    back = reader.load("validate", SCEN, 69)
    assert back.split == "validate" and back.timestamp == 69 and back.agent_ids == [12, 3, -1]
    for aid, ref in agents.items():
        got = back.agents[aid]
        np.testing.assert_allclose(got.lidar_pose, ref.lidar_pose, atol=1e-9)
        np.testing.assert_allclose(got.boxes, ref.boxes, atol=1e-9)
        np.testing.assert_array_equal(got.box_ids, ref.box_ids)
        assert got.box_classes == ref.box_classes
        assert got.is_infrastructure == (aid < 0) and got.speed == ref.speed
        if ref.vehicle_pose is not None:
            np.testing.assert_allclose(got.vehicle_pose, ref.vehicle_pose, atol=1e-9)
        if ref.points is None:
            assert got.points is None
        else:
            np.testing.assert_array_equal(got.points[:, :3], ref.points[:, :3])
            np.testing.assert_allclose(got.points[:, 3], ref.points[:, 3], atol=0.5 / 255 + 1e-7)
        if ref.cameras is None:
            assert got.cameras is None
            continue
        assert [c.name for c in got.cameras] == [c.name for c in ref.cameras]
        for c_got, c_ref in zip(got.cameras, ref.cameras):
            np.testing.assert_allclose(c_got.intrinsic, c_ref.intrinsic)
            np.testing.assert_allclose(c_got.cam_to_lidar, c_ref.cam_to_lidar, atol=1e-9)
            np.testing.assert_array_equal(c_got.image, c_ref.image)
            np.testing.assert_allclose(c_got.depth, c_ref.depth, atol=0.5 / 256 + 1e-6)
    # The extrinsic written beside cords is the same camera: LiDAR -> UE4 camera (left-handed).
    meta = read_yaml(tmp_path / "validate" / SCEN / "12" / "000069.yaml")
    flip = np.diag([1.0, -1, 1, 1])
    c2l = agents[12].cameras[1].cam_to_lidar
    np.testing.assert_allclose(np.linalg.inv(meta["camera1"]["extrinsic"]), flip @ c2l @ np.linalg.inv(CV_TO_BODY)
                               @ flip, atol=1e-9)
    np.testing.assert_allclose(meta["vehicles"][120]["extent"][0] * 2, agents[12].boxes[0, 3])


def test_load_without_points_or_images(tmp_path):
    rng = np.random.default_rng(0)
    OPV2VWriter(tmp_path).write_frame(ScenarioFrame(SCEN, 1, {5: _agent(5, rng)}, "train"))
    got = OPV2VReader(tmp_path).load("train", SCEN, 1, load_points=False, load_images=False).agents[5]
    assert got.points is None and got.cameras is None and len(got.boxes) == 5


def test_carla_point_to_the_right_lands_at_negative_y(tmp_path):
    folder = tmp_path / "test" / SCEN / "7"
    folder.mkdir(parents=True)
    (folder / "000000.yaml").write_text("lidar_pose: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]\nvehicles: {}\n")
    write_pcd(folder / "000000.pcd", np.array([[10.0, 2.0, 0.0, 0.5]], np.float32), intensity_field="rgb")
    pts = OPV2VReader(tmp_path).load("test", SCEN, 0).agents[7].points
    np.testing.assert_allclose(pts[0, :3], [10.0, -2.0, 0.0])


# What OpenCDA writes (keys sorted, CARLA world, degrees, half extents, centre offset, python tuples).
OPENCDA_YAML = """\
camera0:
  cords: [100.5, 50.0, 3.5, 0.0, 90.0, 0.0]
  extrinsic:
  - [1.0, 0.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0, 0.5]
  - [0.0, 0.0, 1.0, -1.5]
  - [0.0, 0.0, 0.0, 1.0]
  intrinsic:
  - [335.639852470912, 0.0, 400.0]
  - [0.0, 335.639852470912, 300.0]
  - [0.0, 0.0, 1.0]
camera1:
  cords: [99.0, 50.0, 3.5, 0.0, -30.0, 0.0]
  intrinsic: [[335.64, 0.0, 400.0], [0.0, 335.64, 300.0], [0.0, 0.0, 1.0]]
ego_speed: 18.49
lidar_pose: !!python/tuple [100.0, 50.0, 2.0, 0.0, 90.0, 0.0]
plan_trajectory:
- [100.0, 52.0, 18.0]
predicted_ego_pos: [100.1, 50.2, 0.3, 0.0, 90.0, 0.0]
true_ego_pos: [100.0, 50.0, 0.3, 0.0, 90.0, 0.0]
vehicles:
  641:
    angle: [0.0, 90.0, 0.0]
    center: [0.0, 0.0, 0.75]
    extent: [2.2, 0.9, 0.75]
    location: [98.0, 60.0, 0.0]
    speed: 20.1
  650:
    angle: [0.0, 180.0, 0.0]
    center: [0.1, 0.0, 0.7]
    extent: [2.0, 1.0, 0.7]
    location: [110.0, 45.0, 0.0]
    speed: 0.0
"""


def _opencda_folder(root):
    folder = root / "train" / SCEN / "641"
    folder.mkdir(parents=True)
    (folder / "000069.yaml").write_text(OPENCDA_YAML)
    (folder / "000069_additional.yaml").write_text("this: [is, skipped\n")
    write_image(folder / "000069_camera0.png", np.zeros((600, 800, 3), np.uint8))  # OPV2V's size, cx = 400
    pts = np.array([[10.0, 2.0, 0.0, 0.2], [0.5, 0.3, -1.0, 0.9], [-30.0, -4.0, 0.5, 1.0]], np.float32)
    write_pcd(folder / "000069.pcd", pts, encoding="ascii", intensity_field="rgb")
    return folder


def test_hand_written_opencda_frame(tmp_path):
    _opencda_folder(tmp_path)
    reader = OPV2VReader(tmp_path)
    assert reader.index().timestamps == {"train": {SCEN: [69]}}
    agent = reader.load("train", SCEN, 69).agents[641]
    # LiDAR at (100, 50, 2) facing CARLA +y. Vehicle 641: 10 m ahead, 2 m right -> (10, -2), same heading.
    # Vehicle 650: centre (110.1, 45, 0.7), i.e. 5 m behind and 10.1 m left, turned 90 deg clockwise.
    expected = np.array([[10.0, -2.0, -1.25, 4.4, 1.8, 1.5, 0.0], [-5.0, 10.1, -1.3, 4.0, 2.0, 1.4, -np.pi / 2]])
    np.testing.assert_allclose(agent.boxes, expected, atol=1e-9)
    np.testing.assert_array_equal(agent.box_ids, [641, 650])
    assert agent.box_classes == ["Car", "Car"] and agent.speed == pytest.approx(18.49)
    np.testing.assert_allclose(agent.vehicle_pose[:3, 3], [100.0, -50.0, 0.3])
    # The point on the ego car is dropped; the others are converted to y-left.
    np.testing.assert_allclose(agent.points[:, :3], [[10.0, -2.0, 0.0], [-30.0, 4.0, 0.5]], atol=1e-6)
    np.testing.assert_allclose(agent.points[:, 3], [51 / 255, 1.0], atol=1e-6)
    # Only camera0 has an image (fewer than 4 cameras); it sits 1.5 m above, 0.5 m left, looking forward.
    assert [c.name for c in agent.cameras] == ["camera0"]
    cam = agent.cameras[0]
    np.testing.assert_allclose(cam.cam_to_lidar[:3, 3], [0.0, 0.5, 1.5], atol=1e-9)
    np.testing.assert_allclose(cam.cam_to_lidar[:3, :3], CV_TO_BODY[:3, :3], atol=1e-12)
    assert cam.intrinsic[0, 2] == 400.0
    kept = OPV2VReader(tmp_path, drop_ego_points=False).load("train", SCEN, 69).agents[641]
    assert len(kept.points) == 3


def test_extrinsic_fallback_matches_cords(tmp_path):
    folder = _opencda_folder(tmp_path)
    meta = read_yaml(folder / "000069.yaml")
    reader = OPV2VReader(tmp_path)
    pose = carla_to_matrix(meta["lidar_pose"])
    _, from_cords = reader.camera_calibration(folder / "000069.yaml", meta, 0, pose)
    del meta["camera0"]["cords"]
    _, from_extrinsic = reader.camera_calibration(folder / "000069.yaml", meta, 0, pose)
    np.testing.assert_allclose(from_extrinsic, from_cords, atol=1e-9)


def test_agent_order_rule():
    assert sort_agent_folders(["650", "-2", "1000", "641", "-1", "notes"]) == ["1000", "641", "650", "-1", "-2"]


@pytest.mark.parametrize("old,new,words", [
    ("lidar_pose: !!python/tuple [100.0, 50.0, 2.0, 0.0, 90.0, 0.0]\n", "", "missing key 'lidar_pose'"),
    ("lidar_pose: !!python/tuple [100.0, 50.0, 2.0, 0.0, 90.0, 0.0]", "lidar_pose: [100.0, 50.0, 2.0]",
     "shape"),
    ("cords: [100.5, 50.0, 3.5, 0.0, 90.0, 0.0]", "cords: [100.5, .nan, 3.5, 0.0, 90.0, 0.0]", "non-finite"),
    ("  - [0.0, 0.0, 1.0]\ncamera1", "camera1", "shape"),
    ("    extent: [2.2, 0.9, 0.75]\n", "", "missing key 'extent' in vehicles[641]"),
    ("    location: [110.0, 45.0, 0.0]", "    location: [110.0, ten, 0.0]", "not a numeric array"),
    ("  650:", "  car650:", "not an integer"),
    ("ego_speed: 18.49", "ego_speed: [18.49", "bad YAML"),
])
def test_bad_yaml_values(tmp_path, old, new, words):
    folder = _opencda_folder(tmp_path)
    assert old in OPENCDA_YAML
    (folder / "000069.yaml").write_text(OPENCDA_YAML.replace(old, new))
    with pytest.raises(DataFormatError) as info:
        OPV2VReader(tmp_path).load("train", SCEN, 69)
    assert info.value.path == folder / "000069.yaml"
    assert words in info.value.problem, info.value.problem


def test_corrupt_camera_file_is_reported(tmp_path):
    folder = _opencda_folder(tmp_path)
    (folder / "000069_camera0.png").write_bytes(b"\x89PNG\r\n\x1a\nbroken")
    with pytest.raises(DataFormatError, match="corrupt") as info:
        OPV2VReader(tmp_path).load("train", SCEN, 69)
    assert info.value.path.name == "000069_camera0.png"


def test_writer_refuses_unrepresentable_frames(tmp_path):
    rng = np.random.default_rng(0)
    rsu = _agent(4, rng)
    rsu.is_infrastructure = True
    with pytest.raises(ValueError, match="negative id"):
        OPV2VWriter(tmp_path).write_frame(ScenarioFrame(SCEN, 0, {4: rsu}, "train"))
    with pytest.raises(ValueError, match="split"):
        OPV2VWriter(tmp_path).write_frame(ScenarioFrame(SCEN, 0, {1: _agent(1, rng)}, "val"))
    with pytest.raises(DataFormatError, match="not found"):
        OPV2VReader(tmp_path / "nowhere")


def test_v2xset_five_digit_stems(tmp_path):
    folder = _opencda_folder(tmp_path)
    for p in list(folder.iterdir()):
        p.rename(folder / p.name[1:])  # 000069.yaml -> 00069.yaml, as V2XSet names its files
    reader = OPV2VReader(tmp_path)
    assert reader.index().timestamps == {"train": {SCEN: [69]}}
    agent = reader.load("train", SCEN, 69).agents[641]
    assert len(agent.points) == 2 and [c.name for c in agent.cameras] == ["camera0"]


# ------------------------------------------------------------------ hostile values (issue #15)
_BOMB = "a0: &a0 [x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 9)}]\n" for i in range(1, 9))
_POSE = "lidar_pose: !!python/tuple [100.0, 50.0, 2.0, 0.0, 90.0, 0.0]"
_EXTENT = "    extent: [2.2, 0.9, 0.75]"
_INTRINSIC = ("  intrinsic:\n  - [335.639852470912, 0.0, 400.0]\n  - [0.0, 335.639852470912, 300.0]\n"
              "  - [0.0, 0.0, 1.0]\n")


@pytest.mark.parametrize("old,new,words", [
    (_POSE, "lidar_pose: [" + "9" * 400 + ", 50.0, 2.0, 0.0, 90.0, 0.0]", "lidar_pose holds an integer of about"),
    (_POSE, "lidar_pose: [100.0, 5.0e+6, 2.0, 0.0, 90.0, 0.0]", "lidar_pose position"),
    (_POSE, "lidar_pose: [100.0, 50.0, 2.0, 0.0, 1.0e+5, 0.0]", "lidar_pose angles"),
    ("true_ego_pos: [100.0,", "true_ego_pos: [1.0e+300,", "true_ego_pos position"),
    ("ego_speed: 18.49", "ego_speed: 1.0e+9", "ego_speed holds 1e+09, beyond"),
    ("cords: [100.5, 50.0, 3.5, 0.0, 90.0, 0.0]", "cords: [100.5, 50.0, 3.5e+7, 0.0, 90.0, 0.0]",
     "camera0.cords position"),
    ("  - [335.639852470912, 0.0, 400.0]", "  - [1.0e+200, 0.0, 400.0]", "camera0.intrinsic holds 1e+200"),
    ("  - [0.0, 0.0, 1.0]\ncamera1", "  - [0.0, 0.0, 0.0]\ncamera1", "camera0.intrinsic is not a pinhole matrix"),
    ("  cords: [100.5, 50.0, 3.5, 0.0, 90.0, 0.0]\n  extrinsic:\n  - [1.0, 0.0, 0.0, 0.0]",
     "  extrinsic:\n  - [0.0, 0.0, 0.0, 0.0]", "camera0.extrinsic is not a rigid transform"),
    # issue 30: a mirrored camera extrinsic, an absurd skew, duplicate keys (PyYAML keeps the last silently)
    ("  cords: [100.5, 50.0, 3.5, 0.0, 90.0, 0.0]\n  extrinsic:\n  - [1.0, 0.0, 0.0, 0.0]",
     "  extrinsic:\n  - [-1.0, 0.0, 0.0, 0.0]", "camera0.extrinsic is not a rotation (det = -1.000, a mirror)"),
    ("  - [335.639852470912, 0.0, 400.0]", "  - [335.639852470912, 500000.0, 400.0]",
     "camera0.intrinsic has a skew of 500000 px"),
    ("ego_speed: 18.49", "ego_speed: 18.49\nlidar_pose: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]",
     "found duplicate key 'lidar_pose' (first at line 16)"),
    ("vehicles:\n  641:", "vehicles: {}\nvehicles:\n  641:", "found duplicate key 'vehicles'"),
    ("  650:", "  641:", "found duplicate key 641 (first at line 22)"),
    ("    speed: 20.1\n", "    speed: 20.1\n    extent: [2.2, 0.9, 0.75]\n", "found duplicate key 'extent'"),
    ("  650:", "  " + "1" * 30 + ":", "id 111111111111111111111111111111 does not fit a 64-bit integer"),
    ("  650:", "  true:", "vehicle id True is not an integer"),
    ("  650:", "  650.5:", "vehicle id 650.5 is not an integer"),
    (_EXTENT, "    extent: [1e308, 0.9, 0.75]", "vehicles[641].extent holds 1e+308, beyond the plausible range +-25"),
    (_EXTENT, "    extent: [0.0, 0.0, 0.0]", "vehicles[641].extent [0.0, 0.0, 0.0]: half sizes must be > 0"),
    (_EXTENT, "    extent: [2.2, -0.9, 0.75]", "half sizes must be > 0"),
    ("    location: [98.0, 60.0, 0.0]", "    location: [98.0, 6.0e+6, 0.0]", "vehicles[641].location holds 6e+06"),
    ("    speed: 20.1\n", "    speed: 20.1\n    type: [Car, {a: 1}]\n",
     "vehicles[641].type must be a class name (a string), got ['Car', {'a': 1}]"),
    (_EXTENT, "    extent: *a8", "alias bomb"),
    (_INTRINSIC, "  intrinsic: *a8\n", "alias bomb"),
])
def test_implausible_or_hostile_values_are_clear_errors(tmp_path, old, new, words):
    folder = _opencda_folder(tmp_path)
    assert old in OPENCDA_YAML
    (folder / "000069.yaml").write_text((_BOMB if "*a8" in new else "") + OPENCDA_YAML.replace(old, new, 1))
    with pytest.raises(DataFormatError) as info:
        OPV2VReader(tmp_path).load("train", SCEN, 69)
    assert info.value.path == folder / "000069.yaml"
    assert words in info.value.problem, info.value.problem
    assert "\n" not in str(info.value) and len(str(info.value)) < 400


def test_image_size_must_match_the_intrinsics(tmp_path):
    folder = _opencda_folder(tmp_path)
    text = OPENCDA_YAML.replace("400.0]", "128.0]").replace("300.0]", "96.0]")  # intrinsics of 256x192 images
    (folder / "000069.yaml").write_text(text)
    write_image(folder / "000069_camera0.png", np.zeros((384, 512, 3), np.uint8))
    with pytest.raises(DataFormatError) as info:
        OPV2VReader(tmp_path).load("train", SCEN, 69)
    assert info.value.path == folder / "000069_camera0.png"
    assert "image is 512x384 but camera0.intrinsic in 000069.yaml puts the principal point at (128, 96)" \
        in info.value.problem
    write_image(folder / "000069_camera0.png", np.zeros((192, 256, 3), np.uint8))
    assert OPV2VReader(tmp_path).load("train", SCEN, 69).agents[641].cameras[0].image.shape == (192, 256, 3)


def test_frames_left_out_are_warned_about_and_listed(tmp_path):
    rng = np.random.default_rng(0)
    writer = OPV2VWriter(tmp_path, pcd_encoding="binary")
    for t in (0, 1):
        writer.write_frame(ScenarioFrame(SCEN, t, {1: _agent(1, rng, cameras=1), 2: _agent(2, rng, cameras=0)},
                                         "test"))
    ego = tmp_path / "test" / SCEN / "1"
    (ego / "000001.yaml").unlink()  # the ego's YAML is gone, its PCD and PNGs remain
    reader = OPV2VReader(tmp_path)
    with pytest.warns(UserWarning, match="1 frame\\(s\\) have sensor files but no frame YAML"):
        index = reader.index()
    assert index.timestamps == {"test": {SCEN: [0]}}
    problems = [(p.path.name, p.problem) for p in reader.problems()]
    assert problems == [("1", "1 frame(s) have sensor files but no frame YAML and are left out (first: "
                              "000001.pcd, 000001_camera0.png, 000001_camera0_depth.png)"),
                        ("2", "1 frame(s) that the first agent (1) lacks are left out (first 000001)")]


def test_folder_and_file_names_beyond_int64_are_not_ids(tmp_path):
    assert sort_agent_folders(["1" * 19, "12", "-" + "3" * 19, "\u0663"]) == ["12"]
    folder = _opencda_folder(tmp_path)
    (folder / ("1" * 19 + ".yaml")).write_text(OPENCDA_YAML)
    assert OPV2VReader(tmp_path).agent_timestamps("train", SCEN, 641) == [69]


def test_an_unreadable_folder_is_one_error_naming_it(tmp_path, monkeypatch):
    (tmp_path / "test" / "scene_a" / "641").mkdir(parents=True)
    reader = OPV2VReader(tmp_path)
    real = type(tmp_path).iterdir

    def iterdir(self):
        if self.name == "641":
            raise PermissionError(13, "Permission denied")
        return real(self)

    monkeypatch.setattr(type(tmp_path), "iterdir", iterdir)
    with pytest.raises(DataFormatError, match=r"641: cannot list the folder \(Permission denied\)"):
        reader.agent_timestamps("test", "scene_a", 641)
