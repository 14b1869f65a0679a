"""`bm2cp eval`'s bootstrap intervals over scenes: in the result file and the table, the scenes stored in the
predictions file, and `bm2cp score` on that file giving the same intervals (same frames, scenes and seed)."""

from __future__ import annotations

import json

import pytest
import yaml

from bm2cp.cli import main
from bm2cp.data.collate import Collator
from bm2cp.engine.evaluate import EvalRequest, evaluate_checkpoint
from bm2cp.engine.trainer import train
from bm2cp.eval.predictions import load_predictions
from engine_helpers import TinyDataset, TinyDetector, tiny_config, tiny_factory


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    run = tmp_path_factory.mktemp("eval_bootstrap") / "run"
    cfg = tiny_config()
    cfg.optim.epochs = 1
    train(cfg, run_dir=run, factory=tiny_factory)
    return run


def _evaluate(req):
    return evaluate_checkpoint(req, build_model=lambda cfg: TinyDetector(),
                               build_dataset=lambda cfg, split, **kw: TinyDataset(7, 3),
                               build_collate=lambda cfg: Collator())


def test_eval_intervals_match_score_of_its_predictions(trained, tmp_path, capsys):
    preds = tmp_path / "preds.npz"
    report = _evaluate(EvalRequest(path=trained, save_predictions=preds, out=tmp_path / "res.yaml", bootstrap=200,
                                   bootstrap_seed=3))
    data = yaml.safe_load((tmp_path / "res.yaml").read_text())
    box = data["ap_interval"]
    # TinyDataset(7): scenes scene0 (4 frames) and scene1 (3 frames).
    assert (box["unit"], box["units"], box["unit_source"], box["replicates"], box["seed"]) == \
        ("scene", 2, "stored", 200, 3)
    assert set(box["lower"]) == set(data["ap"]) == {"0.3", "0.5", "0.7"}
    assert "[95% interval]: percentile bootstrap over 2 scenes" in report.table
    assert [f.scene for f in load_predictions(preds).frames] == ["scene0"] * 4 + ["scene1"] * 3

    assert main(["score", str(preds), "--bootstrap", "200", "--bootstrap-seed", "3",
                 "--out", str(tmp_path / "score.json")]) == 0
    score = json.loads((tmp_path / "score.json").read_text())
    assert score["ap"] == data["ap"]
    for key in ("lower", "upper"):
        assert score["ap_interval"][key] == pytest.approx(box[key])

    off = _evaluate(EvalRequest(path=trained, out=tmp_path / "off.yaml", bootstrap=0))
    assert "ap_interval" not in off.result and "interval" not in off.table
