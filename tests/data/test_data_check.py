"""check-dataset: a good folder passes, a broken folder reports every problem with its file and exits 1."""

from __future__ import annotations

import json
import re
import time

import numpy as np
import pytest

from bm2cp.cli import main
from bm2cp.data.check import check_dataset
from bm2cp.data.dair_writer import DAIRWriter
from bm2cp.data.io import read_yaml, write_image, write_yaml
from bm2cp.data.opv2v import OPV2VWriter
from bm2cp.data.types import AgentFrame, CameraView, ScenarioFrame
from bm2cp.geometry.poses import pose_from_xyz_yaw


def _agent(aid: int, rng, *, cams: int = 2, infra: bool | None = None) -> AgentFrame:
    c2l = np.eye(4)
    c2l[:3, :3] = [[0, 0, 1], [-1, 0, 0], [0, -1, 0]]
    cameras = [CameraView(name=f"camera{k}", image=np.full((6, 8, 3), 40 * k, np.uint8),
                          intrinsic=np.array([[5.0, 0, 4], [0, 5, 3], [0, 0, 1]]), cam_to_lidar=c2l)
               for k in range(cams)]
    return AgentFrame(agent_id=aid, lidar_pose=pose_from_xyz_yaw(aid, 0, 1.8, 0.1),
                      points=rng.uniform([3, 3, -1, 0], [20, 20, 1, 1], (50, 4)).astype(np.float32),
                      cameras=cameras or None, boxes=np.array([[10.0, 2, 0, 4, 2, 1.5, 0.2]]),
                      box_ids=np.array([99]), box_classes=["Car"],
                      is_infrastructure=aid < 0 if infra is None else infra)


def _opv2v(root, rng):
    writer = OPV2VWriter(root, pcd_encoding="binary")
    for scenario, split in (("2021_01_01_00_00_00", "train"), ("2021_01_02_00_00_00", "test")):
        for t in (0, 1, 2):
            writer.write_frame(ScenarioFrame(scenario, t, {1: _agent(1, rng), -1: _agent(-1, rng, cams=1)}, split))
        writer.write_protocol(split, scenario, {"seed": 0})
    return root


def test_check_good_opv2v_and_dair(tmp_path, capsys):
    rng = np.random.default_rng(0)
    root = _opv2v(tmp_path / "opv2v", rng)
    report = check_dataset(root)
    assert report.ok and report.warnings == []
    train = report.splits["train"]
    assert (train.scenarios, train.frames, train.checked, len(train.agents), train.agent_frames) == (1, 3, 3, 2, 6)
    assert (train.cameras, train.boxes, train.points) == (9, 6, 300)
    assert main(["check-dataset", str(root), "--no-progress"]) == 0
    out = capsys.readouterr().out
    assert "result: OK" in out and "problems: 0" in out

    with DAIRWriter(tmp_path / "dair") as writer:
        for t in range(3):
            writer.write_frame(ScenarioFrame("s", t, {0: _agent(0, rng, cams=1), 1: _agent(1, rng, cams=1, infra=True)},
                                             "train" if t < 2 else "validate"))
    (tmp_path / "dair" / "test.json").unlink()
    report = check_dataset(tmp_path / "dair")
    assert report.ok, report.render()
    assert report.splits["train"].frames == 2 and report.splits["train"].cameras == 4
    assert report.splits["validate"].boxes == 1 and report.splits["train"].points == 200


def test_check_broken_opv2v_reports_everything(tmp_path, capsys):
    root = _opv2v(tmp_path, np.random.default_rng(1))
    a = root / "train" / "2021_01_01_00_00_00" / "1"
    b = root / "train" / "2021_01_01_00_00_00" / "-1"
    pcd = (a / "000000.pcd").read_bytes()
    (a / "000000.pcd").write_bytes(pcd[:-30])                              # truncated PCD
    (a / "000000_camera1.png").write_bytes(b"\x89PNG\r\n\x1a\n garbage")   # corrupt PNG, same agent-frame
    (a / "000001.yaml").write_text("lidar_pose: [1, 2\n")                  # bad YAML
    text = (a / "000002.yaml").read_text().replace("lidar_pose:", "pose:")
    (a / "000002.yaml").write_text(text)                                   # missing key
    (a / "000002_camera5.png").write_bytes((a / "000002_camera0.png").read_bytes())  # image, no calibration
    for f in b.glob("000002*"):
        f.unlink()                                                         # RSU lacks a frame
    (b / "000001_camera0.png").unlink()                                    # missing camera file
    (root / "test" / "2021_01_02_00_00_00" / "data_protocol.yaml").unlink()

    report = check_dataset(root)
    found = {(p.path.split("/")[-1], p.problem.split(":")[0][:25]) for p in report.problems}
    assert len(report.problems) == 5, report.render()
    names = sorted(p.path.split("/")[-1] for p in report.problems)
    assert names == ["000000.pcd", "000000_camera1.png", "000001.yaml", "000002.yaml", "000002_camera5.png"], found
    assert any("truncated" in p.problem for p in report.problems)
    assert any("missing key 'lidar_pose'" in p.problem for p in report.problems)
    warned = " | ".join(str(w) for w in report.warnings)
    assert "lacks 1 of the ego's frames" in warned and "camera0 has no image file" in warned
    assert "data_protocol.yaml" in warned

    assert main(["check-dataset", str(root), "--no-progress"]) == 1
    out = capsys.readouterr().out
    assert "problems: 5" in out and "000002_camera5.png" in out and "result: 5 problem(s) found" in out

    quick = check_dataset(root, quick=True)  # nothing decoded: the truncated PCD goes unseen, a garbage PNG header not
    assert sorted(p.path.split("/")[-1] for p in quick.problems) == ["000000_camera1.png", "000001.yaml",
                                                                     "000002.yaml", "000002_camera5.png"]
    some = check_dataset(root, max_frames=1)
    assert some.splits["train"].checked == 1 and some.splits["train"].frames == 3


def test_check_broken_dair(tmp_path, capsys):
    rng = np.random.default_rng(2)
    root = tmp_path / "dair"
    with DAIRWriter(root) as writer:
        for t in range(2):
            writer.write_frame(ScenarioFrame("s", t, {0: _agent(0, rng, cams=1), 1: _agent(1, rng, cams=1, infra=True)},
                                             "train"))
    (root / "vehicle-side" / "calib" / "novatel_to_world" / "000000.json").write_text('{"rotation": 1}')
    jpg = root / "infrastructure-side" / "image" / "000001.jpg"
    jpg.write_bytes(jpg.read_bytes()[:200])
    (root / "cooperative" / "label_world" / "000001.json").write_text('[{"type": "Car"}]')
    (root / "vehicle-side" / "velodyne" / "000001.pcd").unlink()
    (root / "train.json").write_text(json.dumps(["000000", "000001", "000042"]))
    report = check_dataset(root)
    text = report.render()
    assert len(report.problems) == 4, text
    assert "novatel_to_world/000000.json: rotation must have shape" in text
    assert "000001.jpg: corrupt or truncated" in text
    assert "label_world/000001.json: missing key '3d_location'" in text
    assert "train.json: 1 frame id(s) of split train" in text
    assert "velodyne/000001.pcd: no point cloud file" in text
    assert main(["check-dataset", str(root), "--no-progress", "--quick"]) == 1


def test_check_not_a_dataset(tmp_path, capsys):
    assert main(["check-dataset", str(tmp_path / "nothing")]) == 2
    assert "dataset folder not found" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["check-dataset", str(tmp_path), "--max-frames", "0"])


# ------------------------------------------------------------------ hostile files through the CLI (issue #15)
_BOMB = "a0: &a0 [x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 9)}]\n" for i in range(1, 9))


def _edit_yaml(path, change) -> None:
    data = read_yaml(path)
    change(data)
    write_yaml(path, data)


def _check_cli(root, capsys) -> tuple[int, str]:
    code = main(["check-dataset", str(root), "--no-progress"])
    out, err = capsys.readouterr()
    assert "Traceback" not in out + err and err == ""
    return code, out


def test_check_reports_every_hostile_file_in_one_line_each(tmp_path, capsys):
    root = _opv2v(tmp_path, np.random.default_rng(3))
    a = root / "train" / "2021_01_01_00_00_00" / "1"
    b = root / "train" / "2021_01_01_00_00_00" / "-1"
    c = root / "test" / "2021_01_02_00_00_00" / "1"
    pcd = (a / "000000.pcd").read_bytes()
    (a / "000000.pcd").write_bytes(pcd.replace(b"COUNT 1 1 1 1", b"COUNT 1 1 1 99999999999999999"))
    cut = pcd.index(b"DATA binary\n") + len(b"DATA binary\n")
    (a / "000001.pcd").write_bytes(pcd[:cut] + np.random.default_rng(0).bytes(len(pcd) - cut))
    (a / "000002.pcd").write_bytes(pcd.replace(b"WIDTH 50", b"WIDTH 25").replace(b"POINTS 50", b"POINTS 25"))
    text = (b / "000000.yaml").read_text()
    (b / "000000.yaml").write_text(_BOMB + re.sub(r"extent: \[[^\]]*\]", "extent: *a8", text, count=1))
    _edit_yaml(b / "000001.yaml", lambda d: d["vehicles"][99].update(extent=[1e308, 1.0, 0.75]))
    _edit_yaml(b / "000002.yaml", lambda d: d["vehicles"][99].update(type=["Car", {"a": 1}]))
    _edit_yaml(c / "000000.yaml", lambda d: d.update(lidar_pose=[10**400, 0, 0, 0, 0, 0]))
    _edit_yaml(c / "000001.yaml", lambda d: d.update(vehicles={10**30: d["vehicles"][99]}))
    _edit_yaml(c / "000002.yaml", lambda d: d["vehicles"][99].update(extent=[0.0, 0.0, 0.0]))
    write_image(c.parent / "-1" / "000000_camera0.png", np.zeros((12, 16, 3), np.uint8))  # K is for 8x6

    start = time.perf_counter()
    code, out = _check_cli(root, capsys)
    assert code == 1 and time.perf_counter() - start < 30
    expected = [
        ("1/000000.pcd", "PCD header COUNT must be between 1 and 4096, got 99999999999999999"),
        ("1/000001.pcd", "points lie beyond +-10000 m"),
        ("1/000002.pcd", "binary PCD data has 400 bytes more than POINTS 25"),
        ("-1/000000.yaml", "its aliases expand to more than 1,000,000 values (an alias bomb); refused"),
        ("-1/000001.yaml", "vehicles[99].extent holds 1e+308, beyond the plausible range"),
        ("-1/000002.yaml", "vehicles[99].type must be a class name (a string)"),
        ("1/000000.yaml", "lidar_pose holds an integer of about"),
        ("1/000001.yaml", "id 1000000000000000000000000000000 does not fit a 64-bit integer"),
        ("1/000002.yaml", "vehicles[99].extent [0.0, 0.0, 0.0]: half sizes must be > 0"),
        ("-1/000000_camera0.png", "image is 16x12 but camera0.intrinsic in 000000.yaml puts the principal point"),
    ]
    lines = [line for line in out.splitlines() if line.startswith("  /")]
    for name, words in expected:
        assert any(f"/{name}: " in line and words in line for line in lines), (name, out)
    assert f"problems: {len(expected)}" in out, out


def test_check_reports_frames_left_out_and_empty_splits(tmp_path, capsys):
    root = _opv2v(tmp_path / "a", np.random.default_rng(4))
    ego = root / "train" / "2021_01_01_00_00_00" / "1"
    (ego / "000002.yaml").unlink()  # its PCD and PNGs remain
    code, out = _check_cli(root, capsys)
    assert code == 1 and "problems: 2" in out
    assert f"{ego}: 1 frame(s) have sensor files but no frame YAML and are left out (first: 000002.pcd" in out
    assert "/-1: 1 frame(s) that the first agent (1) lacks are left out (first 000002)" in out

    empty = tmp_path / "b"
    (empty / "train").mkdir(parents=True)
    (empty / "test" / "2021_01_01_00_00_00").mkdir(parents=True)
    code, out = _check_cli(empty, capsys)
    assert code == 1 and "result: OK" not in out
    assert f"{empty / 'train'}: split holds no frame" in out and f"{empty / 'test'}: split holds no frame" in out
