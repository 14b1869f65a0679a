"""Evaluation of a checkpoint: result file keys, predictions file readable by ``bm2cp score``, BEV pictures,
checkpoint/model mismatch, missing paths, --fusion refusal."""

from __future__ import annotations

import json

import pytest
import torch
import yaml

from bm2cp.cli import main
from bm2cp.engine.checkpoint import CheckpointManager, TrainState, load_model_weights, resolve_checkpoint
from bm2cp.engine.evaluate import EvalRequest, evaluate_checkpoint
from bm2cp.engine.fusion_switch import switch_fusion
from bm2cp.engine.trainer import train
from bm2cp.errors import CheckpointError, ConfigError
from bm2cp.eval.predictions import load_predictions
from bm2cp.data.collate import Collator
from engine_helpers import TinyDataset, TinyDetector, tiny_config, tiny_factory


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    run = tmp_path_factory.mktemp("eval") / "run"
    cfg = tiny_config()
    cfg.optim.epochs = 1
    train(cfg, run_dir=run, factory=tiny_factory)
    return run


def _evaluate(req):
    return evaluate_checkpoint(req, build_model=lambda cfg: TinyDetector(),
                               build_dataset=lambda cfg, split, **kw: TinyDataset(7, 3),
                               build_collate=lambda cfg: Collator())


def test_eval_writes_result_predictions_and_pictures(trained, tmp_path, capsys):
    preds = tmp_path / "preds.npz"
    report = _evaluate(EvalRequest(path=trained, save_predictions=preds, viz=2, out=tmp_path / "res.yaml",
                                   max_agents=2, noise_std=0.2))
    data = yaml.safe_load((tmp_path / "res.yaml").read_text())
    for key in ("checkpoint", "model", "split", "collaboration", "noise_xy_std", "sensors", "max_agents", "ap",
                "recall", "num_frames", "num_gt", "communication", "sort_order"):
        assert key in data, key
    assert set(data["ap"]) == {"0.3", "0.5", "0.7"} and data["num_frames"] == 7 and data["split"] == "test"
    assert data["noise_xy_std"] == 0.2 and data["noise_yaw_std_deg"] == 0.2 and data["max_agents"] == 2
    comm = data["communication"]
    assert {"mean_elements", "mean_bytes", "log2_volume", "mean_value_elements"} <= set(comm)
    # Tiny detector: every collaborator sends a 16-value dense message (4 bytes each).
    n_collab = sum(s.num_agents - 1 for s in TinyDataset(7, 3).samples)
    assert comm["mean_elements"] == pytest.approx(16 * n_collab / 7)
    assert comm["mean_bytes"] == pytest.approx(64 * n_collab / 7)
    assert len(report.pictures) == 2 and all(p.stat().st_size > 1000 for p in report.pictures)

    loaded = load_predictions(preds)
    assert len(loaded.frames) == 7 and loaded.metadata["model"] == "tiny"
    assert main(["score", str(preds), "--out", str(tmp_path / "score.json")]) == 0
    score = json.loads((tmp_path / "score.json").read_text())
    assert score["ap"] == data["ap"] and score["num_gt"] == data["num_gt"]
    assert score["communication"]["mean_elements"] == pytest.approx(comm["mean_elements"])


def test_eval_default_result_path_and_per_frame_order(trained):
    report = _evaluate(EvalRequest(path=trained, global_sort=False, name=lambda split: f"{split}_per-frame"))
    assert report.result_path == trained / "eval" / "test_per-frame.yaml"
    assert yaml.safe_load(report.result_path.read_text())["sort_order"] == "per_frame"


def test_checkpoint_from_other_model_names_keys(trained):
    weights, run = resolve_checkpoint(trained)
    assert run == trained and weights.name == "model.safetensors"
    other = TinyDetector(hidden=8)
    other.extra = torch.nn.Linear(2, 2)
    with pytest.raises(CheckpointError) as info:
        load_model_weights(other, weights, model_name="other")
    msg = str(info.value)
    assert str(weights) in msg and "extra.weight" in msg and "missing" in msg
    assert "encoder.weight (16, 4) vs model (8, 4)" in msg and "'tiny'" in msg


def test_missing_and_bad_paths(tmp_path):
    with pytest.raises(CheckpointError, match="no such run folder"):
        resolve_checkpoint(tmp_path / "nope")
    (tmp_path / "empty").mkdir()
    with pytest.raises(CheckpointError, match="neither a checkpoint nor a run folder"):
        resolve_checkpoint(tmp_path / "empty")
    bad = tmp_path / "bad" / "model.safetensors"
    bad.parent.mkdir()
    bad.write_bytes(b"\x08\x00\x00\x00\x00\x00\x00\x00garbage!")
    with pytest.raises(CheckpointError, match="not a readable safetensors"):
        load_model_weights(TinyDetector(), bad)


def test_fusion_switch_refused_for_models_without_strategy():
    with pytest.raises(ConfigError, match="no switchable collaboration"):
        switch_fusion(TinyDetector(), "max", model_name="tiny")


def test_checkpoint_pruning_keeps_best(tmp_path):
    model = TinyDetector()
    opt = torch.optim.Adam(model.parameters())
    mgr = CheckpointManager(directory=tmp_path, keep_last=1)
    first = mgr.save(model=model, optimizer=opt, train=TrainState(step=1), rng={}, model_name="t", config_yaml="")
    mgr.mark_best(first, metric="ap@0.5", value=0.5)
    for step in (2, 3):
        mgr.save(model=model, optimizer=opt, train=TrainState(step=step), rng={}, model_name="t", config_yaml="")
    assert [d.name for d in mgr.step_dirs()] == ["step-00000001", "step-00000003"]
    assert mgr.best() == first and mgr.last().name == "step-00000003"
    assert not list(tmp_path.glob(".tmp-*"))


def test_old_upsampling_checkpoint_names_the_fix(tmp_path):
    from safetensors.torch import save_file

    from bm2cp.engine.checkpoint import FORMAT
    from bm2cp.models.zoo import build_model

    old = build_model("no_fusion", {"scale": "lite", "backbone": {"upsample": "corner"}})
    path = tmp_path / "model.safetensors"
    save_file({k: v.contiguous() for k, v in old.state_dict().items()}, str(path),
              metadata={"format": FORMAT, "model": "no_fusion"})
    with pytest.raises(CheckpointError, match="backbone.upsample=corner"):
        load_model_weights(build_model("no_fusion", {"scale": "lite"}), path, model_name="no_fusion")
    load_model_weights(old, path, model_name="no_fusion")
