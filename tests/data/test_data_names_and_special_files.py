"""Dataset names never become unsafe path components, and what stands where a frame's file should be is
checked as that file: check-dataset reports it with its name and exit 1 (never exit 0 or a traceback)."""

from __future__ import annotations

import json
import os
import shutil
import signal
from pathlib import Path

import numpy as np
import pytest

from bm2cp.cli import main
from bm2cp.data.check import check_dataset
from bm2cp.data.dair import DAIRReader
from bm2cp.data.dair_writer import DAIRWriter
from bm2cp.data.names import check_name, name_problem
from bm2cp.data.opv2v import OPV2VReader, OPV2VWriter
from bm2cp.data.types import AgentFrame, ScenarioFrame
from bm2cp.errors import DataFormatError
from bm2cp.geometry.poses import pose_from_xyz_yaw

SCENARIO = "2021_01_01_00_00_00"


@pytest.fixture(autouse=True)
def _no_hang():
    def hung(signum, frame):
        raise TimeoutError("a reader blocked")

    old = signal.signal(signal.SIGALRM, hung)
    signal.alarm(30)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


def _agent(aid: int, rng, *, infra: bool | None = None) -> AgentFrame:
    return AgentFrame(agent_id=aid, lidar_pose=pose_from_xyz_yaw(aid, 0, 1.8, 0.1),
                      points=rng.uniform([3, 3, -1, 0], [20, 20, 1, 1], (50, 4)).astype(np.float32), cameras=None,
                      boxes=np.array([[10.0, 2, 0, 4, 2, 1.5, 0.2]]), box_ids=np.array([99]), box_classes=["Car"],
                      is_infrastructure=aid < 0 if infra is None else infra)


@pytest.fixture(scope="module")
def opv2v_good(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("opv2v") / "opv2v"
    rng = np.random.default_rng(0)
    writer = OPV2VWriter(root, pcd_encoding="binary")
    for t in (0, 1):
        writer.write_frame(ScenarioFrame(SCENARIO, t, {1: _agent(1, rng), 2: _agent(2, rng)}, "train"))
    writer.write_protocol("train", SCENARIO, {"seed": 0})
    return root


@pytest.fixture
def opv2v(opv2v_good, tmp_path) -> Path:
    shutil.copytree(opv2v_good, tmp_path / "opv2v")
    return tmp_path / "opv2v"


@pytest.fixture(scope="module")
def dair_good(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("dair") / "dair"
    rng = np.random.default_rng(1)
    with DAIRWriter(root) as writer:
        for t in range(2):
            writer.write_frame(ScenarioFrame("s", t, {0: _agent(0, rng), 1: _agent(1, rng, infra=True)}, "train"))
    return root


@pytest.fixture
def dair(dair_good, tmp_path) -> Path:
    shutil.copytree(dair_good, tmp_path / "dair")
    return tmp_path / "dair"


def _check(root: Path, capsys) -> tuple[int, str]:
    code = main(["check-dataset", str(root), "--no-progress"])
    captured = capsys.readouterr()
    assert "Traceback" not in captured.err, captured.err
    return code, captured.out + captured.err


# ----------------------------------------------------------------------------------------------------- names
@pytest.mark.parametrize("name", ["..", ".", "a/../b", "../x", "x/y", "a\\b", "a\x00b", "line\nbreak", "", "a..b",
                                  "x" * 201])
def test_unsafe_names_are_refused(name):
    assert name_problem(name) is not None
    with pytest.raises(DataFormatError, match="scenario"):
        check_name("data_info.json", name, "scenario")


@pytest.mark.parametrize("name", [SCENARIO, "s", "000010", "town-05.v2", "scène"])
def test_safe_names_pass(name):
    assert check_name("f", name, "scenario") == name


@pytest.mark.parametrize("bad", ["../../escape", "a/b", "x\x00y", ".."])
def test_dair_scenario_names_are_refused_by_the_reader_and_reported(dair, capsys, bad):
    info = dair / "cooperative" / "data_info.json"
    records = json.loads(info.read_text())
    records[0]["scenario"] = bad
    info.write_text(json.dumps(records))
    with pytest.raises(DataFormatError, match=r"record 0\.scenario .* holds"):
        DAIRReader(dair)
    lenient = DAIRReader(dair, strict=False)
    assert all(name_problem(s) is None for split in lenient.index().timestamps.values() for s in split)
    code, out = _check(dair, capsys)
    assert code == 1 and "record 0.scenario" in out


def test_opv2v_scenario_folder_with_dots_is_left_out_and_reported(opv2v, capsys):
    shutil.copytree(opv2v / "train" / SCENARIO, opv2v / "train" / "a..b")
    reader = OPV2VReader(opv2v)
    assert reader.scenarios("train") == [SCENARIO]
    assert [e.path.name for e in reader.bad_names("train")] == ["a..b"]
    with pytest.raises(DataFormatError, match="scenario 'a..b' holds"):
        reader.load("train", "a..b", 0)
    code, out = _check(opv2v, capsys)
    assert code == 1 and "a..b: scenario folder name holds '..'" in out


def test_writers_refuse_unsafe_scenario_names(tmp_path):
    rng = np.random.default_rng(2)
    with pytest.raises(DataFormatError, match="holds"):
        OPV2VWriter(tmp_path / "o").write_frame(ScenarioFrame("../up", 0, {1: _agent(1, rng)}, "train"))
    assert not (tmp_path / "up").exists()
    with pytest.raises(DataFormatError, match="holds"):
        with DAIRWriter(tmp_path / "d") as writer:
            writer.write_frame(ScenarioFrame("a/b", 0, {0: _agent(0, rng), 1: _agent(1, rng, infra=True)}, "train"))


# ------------------------------------------------------------------------------- what stands in a file's place
def _yaml(root: Path, agent: int = 1, t: int = 0) -> Path:
    return root / "train" / SCENARIO / str(agent) / f"{t:06d}.yaml"


def _pcd(root: Path, agent: int = 1, t: int = 0) -> Path:
    return root / "train" / SCENARIO / str(agent) / f"{t:06d}.pcd"


def _replace(path: Path, what: str) -> None:
    path.unlink()
    if what == "folder":
        path.mkdir()
    elif what == "fifo":
        os.mkfifo(path)
    elif what == "loop":
        path.symlink_to(path.name)
    elif what == "dev-zero":
        path.symlink_to("/dev/zero")
    elif what == "dangling":
        path.symlink_to(path.parent / "nowhere")


@pytest.mark.parametrize("what, words", [("folder", "is a folder"), ("fifo", "FIFO"),
                                         ("loop", "loop of symbolic links"), ("dev-zero", "character device"),
                                         ("dangling", "file not found")])
@pytest.mark.parametrize("which", ["yaml", "pcd"])
def test_opv2v_frame_file_replaced_is_a_problem_naming_it(opv2v, capsys, what, words, which):
    target = (_yaml if which == "yaml" else _pcd)(opv2v)
    _replace(target, what)
    code, out = _check(opv2v, capsys)
    assert code == 1, out
    assert f"{target}: " in out and words in out, out
    quick = check_dataset(opv2v, quick=True)
    assert any(p.path == str(target) and words in p.problem for p in quick.problems), quick.problems


def test_ego_yaml_replaced_by_a_folder_never_makes_another_agent_the_ego(opv2v):
    _replace(_yaml(opv2v, agent=1), "folder")
    with pytest.raises(DataFormatError, match="is a folder"):
        OPV2VReader(opv2v).load("train", SCENARIO, 0)


def test_seven_digit_stems_are_read(opv2v):
    folder = _yaml(opv2v, agent=2).parent
    for p in folder.iterdir():
        p.rename(folder / ("0" + p.name))
    frame = OPV2VReader(opv2v).load("train", SCENARIO, 1)
    assert sorted(frame.agents) == [1, 2] and frame.agents[2].points is not None


def test_unreadable_agent_folder_is_a_problem_not_a_traceback(opv2v, capsys, monkeypatch):
    folder = _yaml(opv2v, agent=2).parent
    real = Path.iterdir

    def denied(self):
        if self == folder:
            raise PermissionError(13, "Permission denied", str(self))
        return real(self)

    monkeypatch.setattr(Path, "iterdir", denied)
    code, out = _check(opv2v, capsys)
    assert code == 1 and str(folder) in out and "ermission denied" in out, out


def test_name_too_long_is_a_problem_not_a_traceback(opv2v, capsys, monkeypatch):
    folder = _yaml(opv2v, agent=1).parent
    real = Path.iterdir

    def too_long(self):
        if self == folder:
            raise OSError(36, "File name too long", str(self))
        return real(self)

    monkeypatch.setattr(Path, "iterdir", too_long)
    code, out = _check(opv2v, capsys)
    assert code == 1 and str(folder) in out and "file name too long" in out.lower(), out


@pytest.mark.parametrize("what, words", [("folder", "is a folder"), ("fifo", "FIFO"),
                                         ("loop", "loop of symbolic links")])
def test_dair_point_cloud_replaced_is_a_problem_naming_it(dair, capsys, what, words):
    pcd = DAIRReader(dair).frame_paths(0)["veh_pcd"]
    _replace(pcd, what)
    code, out = _check(dair, capsys)
    assert code == 1 and f"{pcd}: " in out and words in out, out
