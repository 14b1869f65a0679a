"""Operating-system errors end in one line naming the file (exit 2), and what was on disk stays intact: a file
name too long, an unreadable folder, ``visualize --out`` on an existing file or a read-only folder, a full disk
during eval, a file size limit (``ulimit -f``) during train, after which ``--resume`` still works."""

from __future__ import annotations

import errno
import os
import resource
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from bm2cp.cli import main, os_error_text
from bm2cp.data.opv2v import OPV2VWriter
from bm2cp.data.types import AgentFrame, ScenarioFrame
from bm2cp.geometry.poses import pose_from_xyz_yaw

PRETRAINED = Path(__file__).resolve().parents[1] / "bm2cp" / "pretrained"
WEIGHTS = PRETRAINED / "lite-no_fusion.safetensors"


def _frame(rng, split: str, t: int) -> ScenarioFrame:
    agents = {}
    for aid, x in ((0, 0.0), (1, 8.0)):
        pts = rng.uniform([-40, -20, -1.75, 0], [40, 20, 0.5, 1], size=(1500, 4)).astype(np.float32)
        agents[aid] = AgentFrame(agent_id=aid, lidar_pose=pose_from_xyz_yaw(x, 0.0, 1.8, 0.0), points=pts,
                                 cameras=None, boxes=np.array([[12.0 - x, 3.0, -1.0, 4.2, 1.8, 1.5, 0.1]]),
                                 box_ids=np.array([10]), box_classes=["Car"])
    return ScenarioFrame(scenario="2021_01_01_00_00_00", timestamp=t, agents=agents, split=split)


@pytest.fixture(scope="module")
def dataset(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("oserr") / "opv2v"
    rng = np.random.default_rng(0)
    writer = OPV2VWriter(root, pcd_encoding="binary", intensity_field="intensity")
    for split in ("train", "validate", "test"):
        for t in range(2):
            writer.write_frame(_frame(rng, split, t))
    return root


def _one_line_error(capsys, *needles: str) -> str:
    err = capsys.readouterr().err
    assert "Traceback" not in err and err.count("\n") == 1, err
    for needle in needles:
        assert needle in err, (needle, err)
    return err


def test_os_error_text_names_the_file_and_stays_short():
    assert os_error_text(PermissionError(13, "Permission denied", "/a/b")) == "/a/b: Permission denied"
    assert os_error_text(OSError(18, "Invalid cross-device link", "/a", None, "/b")) == "/a -> /b: Invalid cross-device link"
    long = os_error_text(OSError(36, "File name too long", "/" + "x" * 5000))
    assert len(long) < 250 and "File name too long" in long


@pytest.mark.parametrize("argv", [
    lambda d: ["check-dataset", str(d / ("x" * 300))],
    lambda d: ["train", str(d / ("y" * 300 + ".yaml"))],
    lambda d: ["eval", str(WEIGHTS), "--out", str(d / ("z" * 300 + ".yaml"))],
])
def test_a_file_name_too_long_is_one_line(tmp_path, capsys, argv):
    assert main(argv(tmp_path)) == 2
    _one_line_error(capsys, "too long")


def test_an_unreadable_folder_is_one_line_naming_it(dataset, tmp_path, capsys, monkeypatch):
    import bm2cp.commands.visualize as visualize

    def denied(root):
        raise PermissionError(errno.EACCES, "Permission denied", str(root))

    monkeypatch.setattr(visualize, "open_dataset", denied)
    assert main(["visualize", str(dataset), "--out", str(tmp_path / "pics")]) == 2
    _one_line_error(capsys, str(dataset), "Permission denied")


def test_visualize_out_on_an_existing_file_or_a_read_only_folder(dataset, tmp_path, capsys, monkeypatch):
    existing = tmp_path / "taken.png"
    existing.write_bytes(b"precious")
    assert main(["visualize", str(dataset), "--out", str(existing)]) == 2
    _one_line_error(capsys, str(existing), "not a folder")
    assert existing.read_bytes() == b"precious"

    import bm2cp.output_paths as output_paths

    locked = tmp_path / "locked"
    locked.mkdir()
    monkeypatch.setattr(output_paths.os, "access", lambda path, mode: Path(path) != locked)
    assert main(["visualize", str(dataset), "--out", str(locked)]) == 2
    _one_line_error(capsys, str(locked), "permission denied")
    assert list(locked.iterdir()) == []


def test_a_full_disk_while_eval_writes_is_one_line_and_the_old_result_stays(dataset, tmp_path, capsys, monkeypatch):
    if not WEIGHTS.is_file() or not Path("/dev/full").exists():
        pytest.skip("needs the packaged weights and /dev/full")
    import bm2cp.data.io.files as files

    out = tmp_path / "result.yaml"
    out.write_text("old: result\n")
    real = files.tempfile.mkstemp

    def full(*args, **kwargs):  # every atomic write lands on a device that is always full (ENOSPC)
        fd, name = real(*args, **kwargs)
        os.close(fd)
        return os.open("/dev/full", os.O_WRONLY), name

    monkeypatch.setattr(files.tempfile, "mkstemp", full)
    code = main(["eval", str(WEIGHTS), f"data.root={dataset}", "data.num_workers=0", "--device", "cpu",
                 "--bootstrap", "0", "--out", str(out)])
    assert code == 2
    _one_line_error(capsys, str(out), "No space left on device")
    assert out.read_text() == "old: result\n"
    assert [p.name for p in tmp_path.iterdir()] == ["result.yaml"]  # no temporary file left behind


def _limited_train(args: list[str], limit: int | None, cwd: Path) -> subprocess.CompletedProcess:
    def set_limit():
        if limit is not None:
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    return subprocess.run([sys.executable, "-m", "bm2cp.cli", "train", "lite-no_fusion", *args], cwd=cwd, env=env,
                          capture_output=True, text=True, preexec_fn=set_limit, timeout=600)


@pytest.mark.timeout(900)
def test_a_file_size_limit_during_train_is_one_line_and_resume_still_works(dataset, tmp_path):
    run = tmp_path / "run"
    args = [f"data.root={dataset}", "optim.epochs=1", "optim.batch_size=1", "run.progress=false",
            "data.num_workers=0", "run.device=cpu", "run.tensorboard=false", "data.augment=null",
            "model.params.pillars.max_pillars_train=500", "model.params.pillars.max_pillars_test=500",
            "--out", str(run)]
    limited = _limited_train(args, 1 << 20, tmp_path)  # 1 MiB: the config and logs fit, a checkpoint does not
    assert limited.returncode == 2, limited.stderr[-3000:]
    err = limited.stderr.strip().splitlines()
    assert "Traceback" not in limited.stderr and err[-1].startswith("bm2cp train: error: "), limited.stderr[-3000:]
    assert "model.safetensors" in err[-1] and "File too large" in err[-1], err[-1]
    assert (run / "config.yaml").is_file()
    leftovers = [p.name for p in (run / "checkpoints").iterdir()] if (run / "checkpoints").exists() else []
    assert leftovers == [], leftovers  # no half-written checkpoint

    resumed = _limited_train([*args, "--resume"], None, tmp_path)
    assert resumed.returncode == 0, resumed.stderr[-3000:]
    assert (run / "checkpoints" / "best.json").is_file()
