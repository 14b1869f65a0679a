"""Exact resume: an interrupted and resumed run follows the uninterrupted run's loss trajectory."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
import torch
from safetensors.torch import load_file

from bm2cp.engine.checkpoint import CheckpointManager
from bm2cp.engine.trainer import RunFolderError, train
from engine_helpers import read_metrics, tiny_config, tiny_factory

HERE = Path(__file__).parent


class Interrupt(Exception):
    pass


def _train_losses(run_dir):
    return [(r["step"], r["loss"]) for r in read_metrics(run_dir) if r["kind"] == "train"]


def _final_weights(run_dir):
    last = CheckpointManager(directory=Path(run_dir) / "checkpoints").last()
    return load_file(str(last / "model.safetensors"))


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    run = tmp_path_factory.mktemp("ref") / "run"
    train(tiny_config(ckpt_interval=2), run_dir=run, factory=tiny_factory)
    return run


def test_resume_in_process_matches_uninterrupted(reference, tmp_path):
    run = tmp_path / "run"

    def stop(state):
        if state.step == 5:  # mid-epoch 1 (6 steps per epoch), one step after the step-4 checkpoint
            raise Interrupt

    with pytest.raises(Interrupt):
        train(tiny_config(ckpt_interval=2), run_dir=run, factory=tiny_factory, on_step=stop)
    with pytest.raises(RunFolderError, match="--resume"):
        train(tiny_config(ckpt_interval=2), run_dir=run, factory=tiny_factory)
    train(tiny_config(ckpt_interval=2), run_dir=run, factory=tiny_factory, resume=True)

    ref = _train_losses(reference)
    assert len(ref) == 18 and [s for s, _ in ref] == list(range(1, 19))
    assert _train_losses(run) == ref  # bitwise: same batches, same dropout masks, same Adam state
    a, b = _final_weights(reference), _final_weights(run)
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)
    vals = [r for r in read_metrics(run) if r["kind"] == "val"]
    assert [r["epoch"] for r in vals] == [1, 2, 3] and all("ap@0.7" in r for r in vals)
    assert (run / "checkpoints" / "best.json").is_file() and (run / "config.yaml").is_file()


SCRIPT = """
import os, signal, sys
from bm2cp.engine.trainer import train
from engine_helpers import tiny_config, tiny_factory

def hook(state):
    if state.step == int(sys.argv[2]):
        os.kill(os.getpid(), signal.SIGKILL)

train(tiny_config(ckpt_interval=3), run_dir=sys.argv[1], factory=tiny_factory, on_step=hook)
"""


def test_resume_after_kill_9(reference, tmp_path):
    """A real SIGKILL in the middle of the second epoch, then ``resume``: same trajectory as the reference
    (checkpoint intervals differ from the reference's: saving a checkpoint draws no random numbers)."""
    script = tmp_path / "run_tiny.py"
    script.write_text(textwrap.dedent(SCRIPT))
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(HERE), os.environ.get("PYTHONPATH", "")])}
    run = tmp_path / "run"
    killed = subprocess.run([sys.executable, str(script), str(run), "8"], env=env, capture_output=True, text=True)
    assert killed.returncode == -signal.SIGKILL, killed.stderr
    assert max(s for s, _ in _train_losses(run)) == 8  # logged past the step-6 checkpoint, then killed
    assert CheckpointManager(directory=run / "checkpoints").last().name == "step-00000006"
    train(tiny_config(ckpt_interval=3), run_dir=run, factory=tiny_factory, resume=True)
    assert "resumed from" in (run / "train.log").read_text()
    assert _train_losses(run) == _train_losses(reference)
    a, b = _final_weights(reference), _final_weights(run)
    assert all(torch.equal(a[k], b[k]) for k in a)


def test_init_from_starts_a_fresh_run_from_given_weights(reference, tmp_path):
    """``model.init_from``: a fresh run's first weights are the file's; a resumed run ignores it."""
    weights = CheckpointManager(directory=reference / "checkpoints").last() / "model.safetensors"
    cfg = tiny_config(ckpt_interval=2)
    cfg.model.init_from = str(weights)
    cfg.optim.lr = 0.0  # Adam with lr 0 leaves the weights as loaded
    run = tmp_path / "run"
    train(cfg, run_dir=run, factory=tiny_factory)
    a, b = load_file(str(weights)), _final_weights(run)
    assert all(torch.equal(a[k], b[k]) for k in a)
    scratch = tiny_config(ckpt_interval=2, seed=5)
    scratch.optim.lr = 0.0
    train(scratch, run_dir=tmp_path / "scratch", factory=tiny_factory)
    assert not all(torch.equal(a[k], v) for k, v in _final_weights(tmp_path / "scratch").items())
    cfg.model.init_from = str(tmp_path / "missing.safetensors")
    from bm2cp.errors import BM2CPError

    with pytest.raises(BM2CPError, match="missing.safetensors"):
        train(cfg, run_dir=tmp_path / "bad", factory=tiny_factory)
