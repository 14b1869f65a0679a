"""``bm2cp replay`` never writes over its inputs or its other outputs (issue 30): ``--out`` onto ``--log`` or
onto ``--key-file`` (directly, through a link, as a hard link), the predictions onto the weights... are
refused in one line, exit 2, before the model is built, with every file unchanged."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from bm2cp.cli import main
from bm2cp.engine.checkpoint import CheckpointManager
from bm2cp.engine.trainer import train
from bm2cp.errors import ConfigError
from bm2cp.runtime import session
from bm2cp.runtime.session import ReplayRequest, replay_checkpoint
from tests.engine.engine_helpers import tiny_config, tiny_factory


@pytest.fixture(scope="module")
def run(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("replay-clash") / "run"
    cfg = tiny_config()
    cfg.optim.epochs = 1
    train(cfg, run_dir=folder, factory=lambda c: tiny_factory(c, n_train=4, n_val=2))
    return folder


@pytest.fixture
def no_build(monkeypatch):
    def refuse(*args, **kwargs):
        raise AssertionError("the model or data was built before the clash was found")

    monkeypatch.setattr(session, "load_replay", refuse)


def _snapshot(*folders: Path) -> dict[str, bytes]:
    return {str(p): p.read_bytes() for f in folders for p in sorted(f.rglob("*")) if p.is_file()}


def test_every_replay_clash_is_refused_and_changes_nothing(run, tmp_path, capsys, no_build):
    key = tmp_path / "fleet.key"
    key.write_bytes(b"0123456789abcdef0123456789abcdef\n")
    os.link(key, tmp_path / "hard.key")
    (tmp_path / "link.yaml").symlink_to(key)
    log = tmp_path / "frames.jsonl"
    log.write_text('{"index": 0}\n')
    weights = CheckpointManager(directory=run / "checkpoints").last() / "model.safetensors"
    out = str(tmp_path / "r.yaml")
    cases = [
        (["--out", str(log), "--log", str(log)], ("--out", "--log", str(log))),
        (["--out", str(key), "--key-file", str(key)], ("--out", "--key-file", str(key))),
        (["--out", str(tmp_path / "link.yaml"), "--key-file", str(key)], ("--key-file", "link.yaml")),
        (["--out", str(tmp_path / "hard.key"), "--key-file", str(key)], ("--key-file", "hard.key")),
        (["--out", out, "--log", str(key), "--key-file", str(key)], ("--log", "--key-file")),
        (["--out", out, "--save-predictions", str(weights)], ("--save-predictions", "the checkpoint")),
        (["--out", out, "--save-predictions", str(tmp_path / "r.frames.jsonl")], ("--save-predictions", "--log")),
        (["--out", str(run / "config.yaml")], ("--out", "the run's config")),
    ]
    before = _snapshot(run, tmp_path)
    for flags, words in cases:
        code = main(["replay", str(run), *flags])
        err = capsys.readouterr().err
        assert code == 2, err
        lines = err.strip().splitlines()
        assert len(lines) == 1 and "Traceback" not in err, err
        assert all(w in lines[0] for w in words), (words, lines[0])
    assert _snapshot(run, tmp_path) == before
    assert not (tmp_path / "r.yaml").exists() and not (run / "eval").exists()


def test_replay_request_clash_raises_config_error(run, tmp_path, no_build):
    key = tmp_path / "fleet.key"
    key.write_bytes(b"k" * 32)
    with pytest.raises(ConfigError, match="--key-file"):
        replay_checkpoint(ReplayRequest(path=run, key_file=key, out=tmp_path / "r.yaml", log=key))
    assert key.read_bytes() == b"k" * 32
