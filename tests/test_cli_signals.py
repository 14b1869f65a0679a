"""A signal to a ``bm2cp`` command ends every process it started (bm2cp.processes): the command is spawned,
signalled once its children run, and must exit 128 + signum within seconds, leaving none of them alive."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from bm2cp.data.opv2v import OPV2VWriter
from bm2cp.data.types import AgentFrame, ScenarioFrame
from bm2cp.geometry.poses import pose_from_xyz_yaw
from bm2cp.processes import (Terminated, _parents, descendants, ending_children_on_signals, raise_if_stopped,
                             stop_descendants)

ROOT = Path(__file__).resolve().parents[1]
PRETRAINED = ROOT / "bm2cp" / "pretrained"


def _frame(rng, split: str, t: int) -> ScenarioFrame:
    agents = {}
    for aid, x in ((0, 0.0), (1, 8.0), (2, -8.0)):
        pts = rng.uniform([-40, -20, -1.75, 0], [40, 20, 0.5, 1], size=(1500, 4)).astype(np.float32)
        agents[aid] = AgentFrame(agent_id=aid, lidar_pose=pose_from_xyz_yaw(x, 0.0, 1.8, 0.0), points=pts,
                                 cameras=None, boxes=np.array([[12.0 - x, 3.0, -1.0, 4.2, 1.8, 1.5, 0.1]]),
                                 box_ids=np.array([10]), box_classes=["Car"])
    return ScenarioFrame(scenario="2021_01_01_00_00_00", timestamp=t, agents=agents, split=split)


@pytest.fixture(scope="module")
def dataset(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("signals") / "opv2v"
    rng = np.random.default_rng(0)
    writer = OPV2VWriter(root, pcd_encoding="binary", intensity_field="intensity")
    for split in ("train", "validate", "test"):
        for t in range(4):
            writer.write_frame(_frame(rng, split, t))
    return root


def _alive(pids: list[int]) -> list[int]:
    live = _parents()  # zombies are not listed: an exited child counts as gone
    return [p for p in pids if p in live]


def _signal_once_children_run(cmd: list[str], *, children: int, signum: int, tmp_path: Path,
                              wait_s: float = 240.0) -> tuple[int, str, list[int]]:
    env = {**os.environ, "OMP_NUM_THREADS": "1", "PYTHONUNBUFFERED": "1"}
    err = open(tmp_path / "stderr.txt", "w+")
    proc = subprocess.Popen(cmd, cwd=tmp_path, env=env, stdout=subprocess.DEVNULL, stderr=err)
    try:
        deadline = time.monotonic() + wait_s
        seen: list[int] = []
        while time.monotonic() < deadline and proc.poll() is None:
            seen = descendants(proc.pid)
            if len(seen) >= children:
                break
            time.sleep(0.2)
        assert proc.poll() is None, (tmp_path / "stderr.txt").read_text()[-3000:]
        assert len(seen) >= children, f"only {len(seen)} children appeared"
        time.sleep(0.5)
        seen = sorted(set(seen) | set(descendants(proc.pid)))
        os.kill(proc.pid, signum)
        code = proc.wait(timeout=20)
        deadline = time.monotonic() + 1  # stopped by the command itself, not found dead later by a watchdog
        while _alive(seen) and time.monotonic() < deadline:
            time.sleep(0.1)
        err.seek(0)
        return code, err.read(), _alive(seen)
    finally:
        if proc.poll() is None:
            proc.kill()
        for pid in _alive(descendants(proc.pid)):
            os.kill(pid, signal.SIGKILL)
        err.close()


@pytest.mark.timeout(400)
def test_sigterm_on_train_with_workers_leaves_no_worker(dataset, tmp_path):
    run = tmp_path / "run"
    cmd = [sys.executable, "-m", "bm2cp.cli", "train", "lite-no_fusion", f"data.root={dataset}", "optim.epochs=1000",
           "optim.batch_size=1", "run.progress=false", "data.num_workers=2", "run.device=cpu", "run.tensorboard=false",
           "data.augment=null", "model.params.pillars.max_pillars_train=500",
           "model.params.pillars.max_pillars_test=500", "--out", str(run)]
    code, err, alive = _signal_once_children_run(cmd, children=2, signum=signal.SIGTERM, tmp_path=tmp_path)
    assert code == 128 + signal.SIGTERM, err
    assert alive == [], f"still alive: {alive}"
    assert "stopped by SIGTERM" in err and "Traceback" not in err, err[-3000:]
    marker = str(run).encode()
    orphans = []
    for pid in _parents():
        try:
            if marker in Path(f"/proc/{pid}/cmdline").read_bytes():
                orphans.append(pid)
        except OSError:
            pass
    assert orphans == []


@pytest.mark.timeout(400)
def test_sigterm_on_replay_with_agent_processes_leaves_no_agent(dataset, tmp_path):
    weights = PRETRAINED / "lite-attention.safetensors"
    if not weights.is_file():
        pytest.skip("packaged weights not present")
    cmd = [sys.executable, "-m", "bm2cp.cli", "replay", str(weights), "--agents-as-processes", f"data.root={dataset}",
           "data.num_workers=0", "data.cooperative.max_agents=3", "--device", "cpu", "--out", str(tmp_path / "r.yaml")]
    code, err, alive = _signal_once_children_run(cmd, children=2, signum=signal.SIGTERM, tmp_path=tmp_path)
    assert code == 128 + signal.SIGTERM, err
    assert alive == [], f"still alive: {alive}"
    assert "Traceback" not in err, err[-3000:]


def test_stop_descendants_ends_a_tree_and_the_context_restores_handlers():
    """Every descendant is stopped but multiprocessing's resource tracker, which must outlive the clean-up of
    the semaphores registered with it (killed, it is relaunched empty and prints a KeyError for each)."""
    from multiprocessing import resource_tracker

    resource_tracker.ensure_running()
    tracker = resource_tracker._resource_tracker._pid  # noqa: SLF001 - the only handle on it
    before = signal.getsignal(signal.SIGTERM)
    child = subprocess.Popen([sys.executable, "-c", "import subprocess, sys, time; "
                              "subprocess.Popen([sys.executable, '-c', 'import time; time.sleep(60)']); time.sleep(60)"])
    try:
        deadline = time.monotonic() + 30
        while len(set(descendants()) - {tracker}) < 2 and time.monotonic() < deadline:
            time.sleep(0.05)
        tree = [pid for pid in descendants() if pid != tracker]
        assert child.pid in tree and len(tree) >= 2 and tracker in descendants()
        with ending_children_on_signals():
            assert signal.getsignal(signal.SIGTERM) is not before
        assert signal.getsignal(signal.SIGTERM) is before
        stopped = stop_descendants(grace_s=2.0)
        assert set(tree) <= set(stopped)
        child.wait(timeout=5)
        deadline = time.monotonic() + 5  # a SIGKILL is delivered when the process next runs: on a busy CPU, later
        while _alive(tree) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert _alive(tree) == []
        assert tracker not in stopped and _alive([tracker]) == [tracker]
    finally:
        if child.poll() is None:
            child.kill()


class _StopsInDel:
    """Delivers the command's SIGTERM handler where Python swallows exceptions (a ``__del__``), as the at-fork
    callback of ``logging`` did when the signal landed there in CI."""

    def __del__(self):
        signal.getsignal(signal.SIGTERM)(signal.SIGTERM, None)


@pytest.mark.parametrize("then", ["raises", "loops", "returns"])
def test_a_stop_swallowed_where_exceptions_cannot_propagate_is_not_lost(then, capsys):
    """The swallowed Terminated is silent (no "Exception ignored" traceback) and comes back: as the cause of what
    the block raises next (the data loader's error once its workers are stopped), at the next step of a loop
    (``raise_if_stopped``), or at the block's end when it returns."""
    raise_if_stopped()  # outside the context: nothing to raise
    with pytest.raises(Terminated) as info:
        with ending_children_on_signals():
            obj = _StopsInDel()
            del obj  # the handler runs in __del__; its Terminated is unraisable
            if then == "raises":
                raise RuntimeError("DataLoader worker (pid(s) 1) exited unexpectedly")
            if then == "loops":
                for _ in range(3):
                    raise_if_stopped()
                pytest.fail("raise_if_stopped did not raise")
    assert info.value.signum == signal.SIGTERM
    if then == "raises":
        assert isinstance(info.value.__cause__, RuntimeError)
    err = capsys.readouterr().err
    assert "Exception ignored" not in err and "Traceback" not in err, err
    raise_if_stopped()  # the stop belonged to that block only
    assert signal.getsignal(signal.SIGTERM) is not signal.SIG_IGN
