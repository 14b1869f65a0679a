"""``eval`` and ``train`` never write over their own inputs or outputs (issue 30): every clash is refused in one
line naming both paths, exit 2, before any model or data is built, and every file keeps its bytes."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from bm2cp.cli import main
from bm2cp.engine.checkpoint import CheckpointManager
from bm2cp.engine.evaluate import EvalRequest, evaluate_checkpoint
from bm2cp.engine.trainer import run_paths, train
from bm2cp.errors import ConfigError
from engine_helpers import tiny_config, tiny_factory


@pytest.fixture(scope="module")
def run(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("clash") / "run"
    cfg = tiny_config()
    cfg.optim.epochs = 1
    train(cfg, run_dir=folder, factory=lambda c: tiny_factory(c, n_train=4, n_val=2))
    return folder


def _snapshot(*folders: Path) -> dict[str, bytes]:
    return {str(p): p.read_bytes() for f in folders for p in sorted(f.rglob("*")) if p.is_file()}


def _weights(run: Path) -> Path:
    return CheckpointManager(directory=run / "checkpoints").last() / "model.safetensors"


def _refused(argv: list[str], capsys, *words: str) -> str:
    code = main(argv)
    err = capsys.readouterr().err
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err, err
    for word in words:
        assert word in lines[0], (word, lines[0])
    return lines[0]


def _no_build(*args, **kwargs):
    raise AssertionError("the model or data was built before the clash was found")


# -- eval ---------------------------------------------------------------------------------------------------
def _eval_cases(run: Path, tmp: Path) -> list[tuple[list[str], tuple[str, ...]]]:
    weights = _weights(run)
    linked = tmp / "ckpts"
    if not linked.exists():
        linked.symlink_to(run / "checkpoints")
    data = tmp / "data"
    data.mkdir(exist_ok=True)
    return [
        (["--save-predictions", str(weights), "--out", str(tmp / "r.yaml")], ("--save-predictions", str(weights))),
        (["--out", str(run / "config.yaml")], ("--out", str(run / "config.yaml"), "the run's config")),
        (["--out", str(tmp / "r.yaml"), "--save-predictions", str(tmp / "r.yaml")], ("--save-predictions", "--out")),
        (["--out", str(linked / "r.yaml")], ("--out", "the run's checkpoints folder")),  # through a link
        (["--out", str(run / "checkpoints" / "r.yaml"), "--viz", "1"], ("checkpoints",)),
        (["--out", str(tmp / "r.yaml"), "--viz", "1", "--save-predictions", str(tmp / "r_viz" / "p.npz")],
         ("--save-predictions", "--viz folder")),
        (["--out", str(data / "r.yaml"), f"data.root={data}"], ("--out", "data.root", str(data))),
        ([f"data.root={tmp / 'r_viz'}", "--out", str(tmp / "r.yaml"), "--viz", "2"], ("--viz folder", "data.root")),
    ]


def test_every_eval_clash_is_refused_and_changes_nothing(run, tmp_path, capsys):
    cases = _eval_cases(run, tmp_path)
    before = _snapshot(run, tmp_path)
    for flags, words in cases:
        _refused(["eval", str(run), *flags], capsys, *words)
    assert _snapshot(run, tmp_path) == before
    assert not (tmp_path / "r.yaml").exists() and not (tmp_path / "r_viz").exists()
    assert not (run / "eval").exists()


def test_eval_clashes_are_found_before_anything_is_built(run, tmp_path):
    weights = _weights(run)
    before = weights.read_bytes()
    hard = tmp_path / "preds.npz"
    os.link(weights, hard)  # a hard link to the weights: the same file under another name
    for req in (EvalRequest(path=run, save_predictions=weights, out=tmp_path / "r.yaml"),
                EvalRequest(path=weights, save_predictions=hard, out=tmp_path / "r.yaml"),
                EvalRequest(path=run, out=run / "config.yaml")):
        with pytest.raises(ConfigError):
            evaluate_checkpoint(req, build_model=_no_build, build_dataset=_no_build, build_collate=_no_build)
    assert weights.read_bytes() == before


# -- train --------------------------------------------------------------------------------------------------
def test_train_clashes_are_refused_before_anything_is_written(run, tmp_path, capsys):
    data = tmp_path / "data"
    data.mkdir()
    cfg = tmp_path / "exp.yaml"
    cfg.write_text("name: x\nrun:\n  device: cpu\n")
    fresh = tmp_path / "fresh"
    fresh.mkdir()
    (fresh / "config.yaml").write_text("name: x\nrun:\n  device: cpu\n# my notes\n")
    linked = tmp_path / "cfg-link.yaml"
    linked.symlink_to(fresh / "config.yaml")
    before = _snapshot(run, tmp_path)
    _refused(["train", str(cfg), f"data.root={data}", "--out", str(data / "run")], capsys, "data.root", str(data))
    _refused(["train", str(cfg), f"model.init_from={_weights(run)}", "--out", str(run), "--resume"], capsys,
             "model.init_from", "the run's checkpoints folder")
    _refused(["train", str(fresh / "config.yaml"), "--out", str(fresh)], capsys, "CONFIG", "the run's config.yaml")
    _refused(["train", str(linked), "--out", str(fresh)], capsys, "CONFIG", str(linked))
    assert _snapshot(run, tmp_path) == before
    assert not (data / "run").exists() and sorted(p.name for p in fresh.iterdir()) == ["config.yaml"]


def test_resuming_from_the_runs_own_config_is_no_clash(run):
    cfg = tiny_config()
    inputs, outputs = run_paths(cfg, run, config_file=run / "config.yaml", resume=True)
    assert all(r.what != "CONFIG" or r.path is None for r in inputs)
    inputs, _ = run_paths(cfg, run, config_file=run / "config.yaml", resume=False)
    assert any(r.what == "CONFIG" and r.path is not None for r in inputs)
