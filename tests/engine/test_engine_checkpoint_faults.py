"""Tampered or interrupted checkpoints: ``--resume`` on a bad ``state.safetensors`` fails in one clear
CheckpointError and leaves the run folder as it was; a kill during pruning leaves nothing half-deleted that a
later start does not clean up, and an incomplete folder is never resumed from."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
import torch
from safetensors import safe_open
from safetensors.torch import load_file, save_file

from bm2cp.engine import checkpoint as checkpoint_module
from bm2cp.engine.checkpoint import CheckpointManager, TrainState
from bm2cp.engine.trainer import train
from bm2cp.errors import CheckpointError
from engine_helpers import TinyDetector, read_metrics, tiny_config, tiny_factory


def _factory(cfg):
    return tiny_factory(cfg, n_train=4, n_val=2)  # 2 steps per epoch


def _config(epochs: int = 1):
    cfg = tiny_config(ckpt_interval=1)
    cfg.optim.epochs = epochs
    return cfg


@pytest.fixture(scope="module")
def reference(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("faults") / "run"
    train(_config(), run_dir=folder, factory=_factory)
    return folder


@pytest.fixture
def run(reference, tmp_path) -> Path:
    folder = tmp_path / "run"
    shutil.copytree(reference, folder)
    return folder


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def _edit_state(folder: Path, edit) -> Path:
    """Rewrite the last checkpoint's state with ``edit(tensors, blob)`` (both changed in place)."""
    path = CheckpointManager(directory=folder / "checkpoints").last() / "state.safetensors"
    with safe_open(str(path), framework="pt") as f:
        meta = f.metadata()
    tensors, blob = load_file(str(path)), json.loads(meta["state"])
    edit(tensors, blob)
    save_file(tensors, str(path), metadata={**meta, "state": json.dumps(blob)})
    return path


def _double_groups(tensors, blob):
    blob["optimizer"]["param_groups"] *= 2


def _junk_rng_bytes(tensors, blob):
    tensors["rng.0.torch_cpu"] = torch.full_like(tensors["rng.0.torch_cpu"], 255)


@pytest.mark.parametrize("edit, words", [
    (lambda t, b: t.update({"optim.x.exp_avg": torch.zeros(2)}), ("unknown tensor key", "optim.x.exp_avg")),
    (lambda t, b: t.update({"optim.99.exp_avg": torch.zeros(2)}), ("optim.99", "no such parameter")),
    (lambda t, b: t.update({"optim.0.exp_avg": torch.zeros(3, 3)}), ("optim.0.exp_avg", "shape")),
    (_double_groups, ("2 parameter group(s)", "optimiser 1")),
    (lambda t, b: b["optimizer"]["param_groups"][0].update(lr="fast"), ("param_groups[0].lr", "fast")),
    (lambda t, b: b["optimizer"]["param_groups"][0].update(amsgrad=True), ("param_groups[0].amsgrad",)),
    (lambda t, b: b["train"].update(epoch="twelve"), ("train.epoch", "twelve")),
    (lambda t, b: b["train"].update(step=3), ("train.step is 3", "folder is step 2")),
    (lambda t, b: b["train"].update(extra=1), ("'train' has unknown key(s) ['extra']",)),
    (lambda t, b: t.update({"rng.0.torch_cpu": torch.zeros(7, dtype=torch.uint8)}), ("rng.0.torch_cpu", "(7,)")),
    (lambda t, b: t.update({"rng.0.python_state": torch.full((625,), -5)}), ("rng.0", "Mersenne Twister")),
    (lambda t, b: t.update({"rng.0.numpy_keys": torch.zeros(3, dtype=torch.int64)}), ("rng.0.numpy_keys",)),
    (_junk_rng_bytes, ("rng.0.torch_cpu", "not a valid generator state", "mt19937")),
])
def test_resume_with_tampered_state_is_one_error_and_loses_nothing(run, edit, words):
    path = _edit_state(run, edit)
    before = _snapshot(run)
    with pytest.raises(CheckpointError) as info:
        train(_config(epochs=2), run_dir=run, factory=_factory, resume=True)
    message = str(info.value)
    assert message.startswith(str(path)) and "\n" not in message
    for word in words:
        assert word in message, (word, message)
    assert _snapshot(run) == before


def _save(mgr: CheckpointManager, step: int) -> Path:
    model = TinyDetector()
    return mgr.save(model=model, optimizer=torch.optim.Adam(model.parameters()), train=TrainState(step=step),
                    rng={}, model_name="tiny", config_yaml="")


class Killed(BaseException):
    pass


def test_kill_during_pruning_leaves_nothing_half_deleted(tmp_path, monkeypatch):
    mgr = CheckpointManager(directory=tmp_path, keep_last=1)
    _save(mgr, 1)
    real_rmtree = shutil.rmtree

    def killed_rmtree(path, *args, **kwargs):  # deletes one file, then the process dies
        next(p for p in sorted(Path(path).iterdir())).unlink()
        raise Killed

    monkeypatch.setattr(checkpoint_module.shutil, "rmtree", killed_rmtree)
    with pytest.raises(Killed):
        _save(mgr, 2)  # prunes step 1
    monkeypatch.setattr(checkpoint_module.shutil, "rmtree", real_rmtree)
    assert [d.name for d in mgr.step_dirs()] == ["step-00000002"]
    assert not any(d.name.startswith("step-") and d.name != "step-00000002" for d in tmp_path.iterdir())
    CheckpointManager(directory=tmp_path).remove_stale()  # what a start or resume does
    assert sorted(d.name for d in tmp_path.iterdir()) == ["step-00000002"]


def test_leftovers_are_cleaned_at_resume_and_never_resumed_from(run):
    ckpts = run / "checkpoints"
    last = CheckpointManager(directory=ckpts).last()
    half = ckpts / "step-00000099"  # a folder half deleted by an older version: weights only
    half.mkdir()
    shutil.copy(last / "model.safetensors", half / "model.safetensors")
    shutil.copytree(last, ckpts / ".deleting-step-00000001-123")
    shutil.copytree(last, ckpts / ".tmp-step-00000003-456")
    (ckpts / "step-notes").mkdir()  # a folder of the user's that only looks like a checkpoint
    assert CheckpointManager(directory=ckpts).last() == last
    train(_config(), run_dir=run, factory=_factory, resume=True)
    assert "resumed from " + str(last) in (run / "train.log").read_text()
    names = sorted(d.name for d in ckpts.iterdir())
    assert not half.exists() and not any(n.startswith((".deleting-", ".tmp-")) for n in names)
    assert "step-notes" in names


@pytest.mark.parametrize("pointer", ['{"checkpoint": "../../elsewhere"}', '["step-00000002"]', "{broken"])
def test_bad_best_pointer(run, pointer):
    (run / "checkpoints" / "best.json").write_text(pointer)
    with pytest.raises(CheckpointError, match="best.json"):
        CheckpointManager(directory=run / "checkpoints").best()


def test_torn_metrics_line_after_a_kill_is_dropped_with_a_note(run):
    metrics = run / "metrics.jsonl"
    metrics.write_text(metrics.read_text() + '{"kind": "train", "st')
    train(_config(), run_dir=run, factory=_factory, resume=True)
    assert read_metrics(run)  # every remaining line parses
    assert "dropped 1 unreadable line(s)" in (run / "train.log").read_text()
