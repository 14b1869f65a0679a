"""One process per run folder (issue 30): a running ``train`` holds an exclusive lock on its run folder; a second
one on the same folder is refused in one line naming the folder and the owner's pid (exit 2) and writes nothing;
the lock of a process killed with ``kill -9`` is released by the OS and taken over."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from bm2cp.cli import main
from bm2cp.engine.run_lock import LOCK_FILE, RunFolderLock, RunFolderLocked
from bm2cp.engine.trainer import train
from engine_helpers import read_metrics, tiny_config, tiny_factory

HERE = Path(__file__).parent

# Trains the tiny model into argv[1]; after its first step it says so in argv[2] and then waits (holding the run
# folder) until it is killed.
HOLDER = """
import sys, time
from pathlib import Path
from bm2cp.engine.trainer import train
from engine_helpers import tiny_config, tiny_factory

def on_step(state):
    if state.step == 1:
        Path(sys.argv[2]).write_text("ready")
        time.sleep(600)

train(tiny_config(ckpt_interval=1), run_dir=sys.argv[1], factory=tiny_factory, on_step=on_step)
"""


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def _start_holder(tmp_path: Path, run: Path) -> subprocess.Popen:
    script = tmp_path / "holder.py"
    script.write_text(textwrap.dedent(HOLDER))
    ready = tmp_path / "ready"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(HERE), os.environ.get("PYTHONPATH", "")]),
           "OMP_NUM_THREADS": "1"}
    proc = subprocess.Popen([sys.executable, str(script), str(run), str(ready)], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    end = time.monotonic() + 240
    while not ready.exists():
        if proc.poll() is not None:
            raise AssertionError(proc.stderr.read().decode()[-3000:])
        if time.monotonic() > end:
            proc.kill()
            raise AssertionError("the holder never finished its first step")
        time.sleep(0.1)
    return proc


@pytest.mark.timeout(400)
def test_second_train_is_refused_and_a_killed_owners_lock_is_taken_over(tmp_path, capsys):
    run = tmp_path / "run"
    holder = _start_holder(tmp_path, run)
    try:
        assert (run / LOCK_FILE).read_text().strip() == str(holder.pid)
        before = _snapshot(run)
        cfg = tmp_path / "exp.yaml"
        cfg.write_text("name: x\nrun:\n  device: cpu\n")
        # a second `bm2cp train` process on the same folder
        second = subprocess.run([sys.executable, "-m", "bm2cp.cli", "train", str(cfg), "--out", str(run)],
                                env={**os.environ, "OMP_NUM_THREADS": "1"}, capture_output=True, text=True,
                                timeout=240)
        assert second.returncode == 2, second.stderr
        lines = second.stderr.strip().splitlines()
        assert len(lines) == 1 and "Traceback" not in second.stderr, second.stderr
        assert str(run) in lines[0] and str(holder.pid) in lines[0], lines[0]
        # ... and one in this process, also with --resume
        with pytest.raises(RunFolderLocked, match=str(holder.pid)):
            train(tiny_config(), run_dir=run, resume=True, factory=tiny_factory)
        assert _snapshot(run) == before
    finally:
        holder.send_signal(signal.SIGKILL)
        holder.wait(timeout=60)
    # The kill -9 left the lock file with the dead pid; the OS released the lock, so a resume takes it over.
    assert (run / LOCK_FILE).read_text().strip() == str(holder.pid)
    summary = train(tiny_config(ckpt_interval=1), run_dir=run, resume=True, factory=tiny_factory)
    assert summary.state.epoch == 3
    assert "resumed from" in (run / "train.log").read_text()
    assert [r["step"] for r in read_metrics(run) if r["kind"] == "train"] == list(range(1, 19))
    assert (run / LOCK_FILE).read_text().strip() == str(os.getpid())
    with RunFolderLock(run):  # released when train returned
        pass


def test_a_locked_folder_refuses_train_in_one_line_and_nothing_is_written(tmp_path, capsys):
    run = tmp_path / "run"
    cfg = tmp_path / "exp.yaml"
    cfg.write_text("name: x\nrun:\n  device: cpu\n")
    with RunFolderLock(run):  # another open file description: conflicts like another process
        before = _snapshot(run)
        assert main(["train", str(cfg), "--out", str(run)]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and str(run) in err[0] and str(os.getpid()) in err[0], err
        assert _snapshot(run) == before and sorted(p.name for p in run.iterdir()) == [LOCK_FILE]
    with RunFolderLock(run) as lock:  # released on exit
        assert lock.held
    assert not lock.held


def test_the_lock_is_released_when_training_fails(tmp_path):
    run = tmp_path / "run"

    def broken(cfg):
        raise RuntimeError("factory failed")

    with pytest.raises(RuntimeError, match="factory failed"):
        train(tiny_config(), run_dir=run, factory=broken)
    with RunFolderLock(run):
        pass


def test_a_forked_child_does_not_keep_a_killed_owners_lock(tmp_path):
    """A data-loader worker forked by the trainer inherits the lock's descriptor; once the trainer is killed the
    lock must be free at once, even while the worker still lives."""
    script = textwrap.dedent(f"""
        import os, signal, sys, time
        from bm2cp.engine.run_lock import RunFolderLock
        RunFolderLock({str(tmp_path)!r}).acquire()
        child = os.fork()
        if child == 0:
            time.sleep(20)
            os._exit(0)
        print(child, flush=True)
        os.kill(os.getpid(), signal.SIGKILL)
    """)
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=60)
    assert proc.returncode == -signal.SIGKILL
    child = int(proc.stdout.split()[0])
    try:
        os.kill(child, 0)  # the forked child still lives ...
        with RunFolderLock(tmp_path) as lock:  # ... and the lock is free
            assert lock.held
    finally:
        try:
            os.kill(child, signal.SIGKILL)
        except ProcessLookupError:
            pass


def test_a_forked_childs_release_leaves_the_parents_lock(tmp_path):
    lock = RunFolderLock(tmp_path).acquire()
    try:
        child = os.fork()
        if child == 0:
            lock.release()  # its copy was closed at the fork: nothing to release
            os._exit(0)
        os.waitpid(child, 0)
        with pytest.raises(RunFolderLocked):
            RunFolderLock(tmp_path).acquire()
    finally:
        lock.release()
