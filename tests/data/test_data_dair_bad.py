"""DAIR-V2X-C bad input: each case is one clear problem naming the file and the key, both through
``bm2cp check-dataset`` (exit 1, the problem listed) and through the reading path of ``bm2cp eval`` (the test
split's dataset, every item: a BM2CPError, one line); never a traceback, a silent accept or a dropped frame."""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any, Callable

import numpy as np
import pytest

from bm2cp.cli import main
from bm2cp.data.dair import DAIRReader
from bm2cp.data.dair_writer import DAIRWriter
from bm2cp.data.types import AgentFrame, CameraView, ScenarioFrame
from bm2cp.engine.builders import build_dataset
from bm2cp.engine.experiment import load_experiment
from bm2cp.errors import BM2CPError, DataFormatError
from bm2cp.geometry.poses import pose_from_xyz_yaw

INFO = "cooperative/data_info.json"
LABEL = "cooperative/label_world/600000.json"
SINGLE_LABEL = "vehicle-side/label/lidar/600000.json"
INTRINSIC = "vehicle-side/calib/camera_intrinsic/600000.json"
NOVATEL = "vehicle-side/calib/novatel_to_world/600000.json"


def _agent(aid: int, rng: np.random.Generator) -> AgentFrame:
    c2l = np.eye(4)
    c2l[:3, :3] = [[0, 0, 1], [-1, 0, 0], [0, -1, 0]]
    camera = CameraView(name="front", image=np.full((12, 16, 3), 90, np.uint8),
                        intrinsic=np.array([[20.0, 0, 8], [0, 20, 6], [0, 0, 1]]), cam_to_lidar=c2l)
    return AgentFrame(agent_id=aid, lidar_pose=pose_from_xyz_yaw(100 + 20 * aid, 50, 1.8, 0.3),
                      points=rng.uniform([3, 3, -1, 0], [20, 20, 1, 1], (40, 4)).astype(np.float32),
                      cameras=[camera], boxes=np.array([[10.0, 2, 0, 4, 2, 1.5, 0.2], [15.0, -3, 0, 4.5, 2, 1.6, 1]]),
                      box_ids=np.array([7, 9]), box_classes=["Car", "Van"], is_infrastructure=aid == 1)


@pytest.fixture(scope="module")
def good(tmp_path_factory) -> Path:
    """Two cooperative frames (vehicle ids 600000, 600001) of split ``test``, written by the project's writer."""
    root = tmp_path_factory.mktemp("dair") / "good"
    rng = np.random.default_rng(15)
    with DAIRWriter(root) as writer:
        for t in (600000, 600001):
            writer.write_frame(ScenarioFrame("s", t, {0: _agent(0, rng), 1: _agent(1, rng)}, "test"))
    return root


@pytest.fixture
def dair(good, tmp_path) -> Path:
    root = tmp_path / "dair"
    shutil.copytree(good, root)
    return root


def _edit(root: Path, target: str, change: Callable[[Any], Any] | str) -> None:
    """Replace ``target`` by ``change`` (raw text) or by what ``change`` makes of its JSON (NaN written as
    JSON's NaN, which Python's reader accepts)."""
    path = root / target
    if isinstance(change, str):
        path.write_text(change)
    else:
        path.write_text(json.dumps(change(json.loads(path.read_text()))))


def _set(key_path: tuple, value: Any) -> Callable[[Any], Any]:
    def change(data: Any) -> Any:
        node = data
        for key in key_path[:-1]:
            node = node[key]
        node[key_path[-1]] = value
        return data
    return change


def _drop(index: int, key: str) -> Callable[[Any], Any]:
    def change(data: list) -> list:
        del data[index][key]
        return data
    return change


def _check_dataset(root: Path, capsys) -> list[str]:
    """``bm2cp check-dataset`` must exit 1 without a traceback; returns the problem lines."""
    code = main(["check-dataset", str(root), "--no-progress"])
    out, err = capsys.readouterr()
    assert "Traceback" not in out + err
    assert code == 1, out + err
    return [line.strip() for line in out.splitlines() if line.startswith(f"  {root}")]


def _eval_read(root: Path, tmp_path: Path) -> None:
    """What ``bm2cp eval`` reads: the test split's dataset built from an experiment config, every item."""
    cfg = tmp_path / "exp.yaml"
    cfg.write_text("name: exp\n")
    dataset = build_dataset(load_experiment(cfg, [f"data.root={root}"]), "test", training=False)
    assert len(dataset) == 2  # never fewer frames than the split lists
    for k in range(len(dataset)):
        dataset[k]


def _assert_one_line(message: str, target: str, words: str) -> None:
    assert target in message and words in message, message
    assert "\n" not in message and len(message) < 400, message


def test_good_fixture_passes(good, tmp_path, capsys):
    assert main(["check-dataset", str(good), "--no-progress"]) == 0
    assert "result: OK" in capsys.readouterr().out
    _eval_read(good, tmp_path)


BAD = [
    # split files: ids are non-negative integers or ASCII digit strings within int64
    ("test.json", '["600000", 1e400]', "item 1 must be a non-negative integer or a string of digits, got inf"),
    ("test.json", '[600000.7, "600001"]', "item 0 must be a non-negative integer or a string of digits, got 600000.7"),
    ("test.json", '["600000", true]', "item 1 must be a non-negative integer"),
    ("test.json", '["600000", "\\u0666\\u0660\\u0660\\u0660\\u0660\\u0661"]', "item 1 must be a non-negative"),
    ("test.json", '["600000", "600_001"]', "item 1 must be a non-negative"),
    ("test.json", '["600000", "99999999999999999999"]', "item 1 does not fit int64"),
    ("test.json", '["600000", -600001]', "item 1 must be from 0 to 2**63 - 1"),
    ("test.json", '{"ids": ["600000"]}', "must hold a list of vehicle frame ids, got a mapping"),
    # issue 30: a frame in two splits (trained on and evaluated on), or twice in one
    ("train.json", '["600001"]', "1 frame id(s) of split test are also in split train (train.json) (first 600001)"),
    ("val.json", '[600000, 600001]', "2 frame id(s) of split test are also in split validate (val.json) (first 600000)"),
    ("test.json", '["600000", "600001", 600000]', "1 frame id(s) listed twice in split test (first 600000)"),
    # records of data_info.json: every key the reader uses; a record that cannot be used is never skipped
    (INFO, _set((0, "scenario"), {"a": 1}), "record 0.scenario must be a non-empty string, got a mapping"),
    (INFO, _drop(1, "vehicle_pointcloud_path"), "missing key 'vehicle_pointcloud_path' in record 1"),
    (INFO, _set((0, "vehicle_pointcloud_path"), "/etc/600000.pcd"), "record 0.vehicle_pointcloud_path = "
                                                                    "'/etc/600000.pcd' must be a relative path"),
    (INFO, _set((0, "cooperative_label_path"), "../../600000.json"), "record 0.cooperative_label_path = "),
    (INFO, _set((1, "infrastructure_pointcloud_path"), "a\nb.pcd"), "must be a relative path inside the dataset"),
    (INFO, _set((0, "vehicle_image_path"), {"a": 1}), "record 0.vehicle_image_path must be a path string"),
    (INFO, _set((0, "vehicle_pointcloud_path"), "vehicle-side/velodyne/6000000000000000000000.pcd"),
     "record 0: the vehicle frame id (file name of vehicle_pointcloud_path) does not fit int64"),
    (INFO, _set((0, "system_error_offset"), {"delta_x": float("nan"), "delta_y": 0}),
     "record 0.system_error_offset.delta_x is not finite"),
    (INFO, _set((0, "system_error_offset"), {"delta_x": 0, "delta_y": 1e12}),
     "record 0.system_error_offset.delta_y = 1e+12 is beyond the plausible range +-1e+07"),
    (INFO, _set((0, "system_error_offset"), [1, 2]), "record 0.system_error_offset must be a mapping, got a list"),
    (INFO, lambda d: d + [d[0]], "record 2: vehicle frame 600000 listed twice"),
    # cooperative labels: ids within int64, typed keys, plausible corners
    (LABEL, _set((0, "id"), 10**30), "object 0.id does not fit int64, got an integer of 31 digits"),
    (LABEL, _set((0, "id"), "1" * 25), "object 0.id does not fit int64"),
    (LABEL, _set((1, "id"), 4.5), "object 1.id must be an integer or a string, got 4.5"),
    (LABEL, _set((1, "id"), True), "object 1.id must be an integer or a string, got true"),
    (LABEL, _set((1, "id"), 7), "object 1 has the id 7 of object 0"),
    (LABEL, _set((0, "type"), ["Car", {"a": 1}]), "object 0.type must be a string, got a list of 2"),
    (LABEL, _set((0, "world_8_points", 3, 0), 1e300), "object 0.world_8_points holds 1e+300, beyond the plausible range"),
    (LABEL, _set((1, "world_8_points"), [[5.0, 5.0, 1.0]] * 8), "object 1.world_8_points: box size l w h = 0 0 0"),
    # calibration: proper rotations, plausible translations
    (NOVATEL, _set(("translation",), [[1e300], [0], [0]]), "translation holds 1e+300, beyond the plausible range +-1e+07"),
    (NOVATEL, _set(("rotation",), [[1, 5, 0], [0, 1, 0], [0, 0, 1]]), "rotation is not a rotation matrix"),
    (NOVATEL, _set(("rotation",), [[1e200, 1e200, 0], [1e200, 1e200, 0], [0, 0, 1]]), "not a rotation matrix"),
    (NOVATEL, _set(("rotation",), [[1, 0, 0], [0, 1, 0], [0, 0, -1]]), "not a rotation matrix (det = -1.000"),
    # camera intrinsics (cam_D: OpenCV plumb_bob, 5 numbers) and their fit to the image
    (INTRINSIC, _set(("cam_D",), {"k1": 0}), "cam_D must be a list of 5 numbers (k1 k2 p1 p2 k3), got a mapping"),
    (INTRINSIC, _set(("cam_D",), [0, 0, 0]), "cam_D must be a list of 5 numbers (k1 k2 p1 p2 k3), got a list of 3"),
    (INTRINSIC, _set(("cam_D",), [0] * 100_000), "got a list of 100000"),
    (INTRINSIC, _set(("cam_D",), [0, 0, 0, 0, "x"]), "cam_D[4] must be a number, got 'x'"),
    (INTRINSIC, _set(("cam_D",), [float("inf"), 0, 0, 0, 0]), "cam_D[0] is not finite"),
    (INTRINSIC, _set(("cam_K",), [20.0, 0, 8, 0, 20, 6, 0, 0, 2]), "cam_K's last row must be 0 0 1"),
    (INTRINSIC, _set(("cam_K",), [1e300, 0, 8, 0, 20, 6, 0, 0, 1]), "cam_K holds 1e+300, beyond the plausible range +-1e+06"),
    (INTRINSIC, _set(("cam_K",), [40.0, 0, 960, 0, 40, 540, 0, 0, 1]),
     "cam_K's principal point (960, 540) lies outside the 16x12 image"),
    # issue 30: intrinsics for an image 1 / 0.6 or 1 / 4 the size of this one, an absurd skew
    (INTRINSIC, _set(("cam_K",), [33.3, 0, 13.33, 0, 33.3, 10, 0, 0, 1]),
     "cam_K's principal point (13.33, 10) lies far from the centre of the 16x12 image"),
    (INTRINSIC, _set(("cam_K",), [5.0, 0, 2, 0, 5, 1.5, 0, 0, 1]),
     "cam_K's principal point (2, 1.5) lies far from the centre of the 16x12 image"),
    (INTRINSIC, _set(("cam_K",), [20.0, 500000, 8, 0, 20, 6, 0, 0, 1]), "cam_K has a skew of 500000 px"),
    (INTRINSIC, lambda d: {**d, "width": 1920, "height": 1080},
     "width x height 1920x1080 differ from the image's 16x12"),
    (INTRINSIC, lambda d: {**d, "width": 16.5, "height": 12}, "width must be an integer from 1 to 100000, got 16.5"),
]


@pytest.mark.parametrize("target,change,words", BAD, ids=[f"{t.split('/')[-1]}-{k}" for k, (t, _, _) in
                                                         enumerate(BAD)])
def test_bad_dair_input_is_one_clear_problem(dair, tmp_path, capsys, target, change, words):
    _edit(dair, target, change)
    problems = _check_dataset(dair, capsys)
    assert any(target in p and words in p for p in problems), problems
    with pytest.raises(BM2CPError) as info:
        _eval_read(dair, tmp_path)
    _assert_one_line(str(info.value), target, words)


@pytest.mark.parametrize("change,words", [
    (_set((0, "3d_dimensions", "l"), 0), "object 0.3d_dimensions: box size l w h = 0 2 1.5 m is not within (0, 100]"),
    (_set((0, "3d_dimensions", "h"), 1e3), "object 0.3d_dimensions.h = 1000 is beyond the plausible range +-100"),
    (_set((0, "3d_location", "x"), "nan"), "object 0.3d_location.x is not finite ('nan')"),
    (_set((1, "3d_location", "y"), [1.0]), "object 1.3d_location.y must be a number, got a list of 1"),
    (_set((1, "rotation"), 1e5), "object 1.rotation holds 100000, beyond the plausible range +-12.56"),
])
def test_bad_single_side_label(dair, capsys, change, words):
    _edit(dair, SINGLE_LABEL, change)
    problems = _check_dataset(dair, capsys)
    assert any(SINGLE_LABEL in p and words in p for p in problems), problems
    with pytest.raises(DataFormatError) as info:
        DAIRReader(dair, labels="single").load("test", "s", 600000)
    _assert_one_line(str(info.value), SINGLE_LABEL, words)


def test_number_beyond_float64_in_a_label(dair, capsys):
    text = (dair / SINGLE_LABEL).read_text()
    (dair / SINGLE_LABEL).write_text(text.replace('"x": ', '"x": 1' + "0" * 400 + ', "_": ', 1))
    problems = _check_dataset(dair, capsys)
    assert any("object 0.3d_location.x must be a number, got an integer of 401 digits" in p for p in problems)
    label = json.loads((dair / LABEL).read_text())
    label[0]["world_8_points"][0][0] = 10**400
    (dair / LABEL).write_text(json.dumps(label))
    with pytest.raises(DataFormatError, match=r"object 0\.world_8_points holds an integer .*beyond float64"):
        DAIRReader(dair).load("test", "s", 600000)


def test_check_dataset_lists_every_bad_record_and_eval_names_the_first(dair, tmp_path, capsys):
    _edit(dair, INFO, lambda d: [{k: v for k, v in d[0].items() if k != "vehicle_pointcloud_path"},
                                 {**d[1], "scenario": 5}])
    problems = _check_dataset(dair, capsys)
    assert [p.split(": ", 1)[1] for p in problems] == [
        "missing key 'vehicle_pointcloud_path' in record 0", "record 1.scenario must be a non-empty string, got 5",
        "2 frame id(s) of split test are not in cooperative/data_info.json (first 600000)"]
    reader = DAIRReader(dair, strict=False)
    assert len(reader.problems()) == 3 and reader.index().frames("test") == []
    with pytest.raises(DataFormatError) as info:
        _eval_read(dair, tmp_path)
    _assert_one_line(str(info.value), INFO, "missing key 'vehicle_pointcloud_path' in record 0 (2 more; "
                                            "bm2cp check-dataset lists them all)")


def test_writer_refuses_to_append_to_a_broken_folder(dair):
    _edit(dair, INFO, _drop(1, "vehicle_pointcloud_path"))
    before = (dair / INFO).read_bytes()
    with pytest.raises(DataFormatError, match="missing key 'vehicle_pointcloud_path' in record 1"):
        DAIRWriter(dair)  # appending would rewrite data_info.json without the record it cannot read
    assert (dair / INFO).read_bytes() == before
