"""``bm2cp train`` / ``bm2cp eval`` bad input: one readable line naming the file and the problem, exit code 2."""

from __future__ import annotations

import pytest

from bm2cp.cli import main
from bm2cp.engine.experiment import load_experiment


def _run(argv, capsys):
    code = main(argv)
    return code, capsys.readouterr().err


def test_unknown_key_names_key_and_file(tmp_path, capsys):
    cfg = tmp_path / "bad.yaml"
    cfg.write_text("optim:\n  learning_rate: 0.1\n")
    code, err = _run(["train", str(cfg)], capsys)
    assert code == 2 and "bad.yaml" in err and "learning_rate" in err and "optim" in err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_wrong_type_names_key_and_file(tmp_path, capsys):
    cfg = tmp_path / "typo.yaml"
    cfg.write_text("optim:\n  epochs: many\n")
    code, err = _run(["train", str(cfg)], capsys)
    assert code == 2 and "typo.yaml" in err and "optim.epochs" in err


def test_bad_override_and_value_checks(tmp_path, capsys):
    cfg = tmp_path / "ok.yaml"
    cfg.write_text("name: ok\n")
    code, err = _run(["train", str(cfg), "data.cooperative.max_agent=3"], capsys)
    assert code == 2 and "max_agent" in err and "ok.yaml" in err
    code, err = _run(["train", str(cfg), "optim.lr=-1"], capsys)
    assert code == 2 and "optim.lr" in err
    code, err = _run(["train", str(cfg), "run.best_metric=ap@0.9"], capsys)
    assert code == 2 and "best_metric" in err
    code, err = _run(["train", str(tmp_path / "missing.yaml")], capsys)
    assert code == 2 and "missing.yaml" in err and "no such config" in err


def test_eval_missing_run_dir_and_bad_flags(tmp_path, capsys):
    code, err = _run(["eval", str(tmp_path / "nowhere")], capsys)
    assert code == 2 and "nowhere" in err and "no such run folder" in err
    code, err = _run(["eval", str(tmp_path), "--out", str(tmp_path / "r.txt")], capsys)
    assert code == 2 and "r.txt" in err


def test_paths_defaults_and_relative_rules(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "cfgs").mkdir()
    (tmp_path / "cfgs" / "exp.yaml").write_text("data:\n  root: ../datasets/x\n")
    cfg = load_experiment(tmp_path / "cfgs" / "exp.yaml")
    assert cfg.data.dataset_root == (tmp_path / "datasets" / "x").resolve()  # relative to the config file
    assert cfg.run.out_dir == "runs/exp"
    (tmp_path / "cfgs" / "plain.yaml").write_text("name: plain\n")
    cfg = load_experiment(tmp_path / "cfgs" / "plain.yaml", ["data.root=elsewhere/d"])
    assert str(cfg.data.dataset_root) == "elsewhere/d"  # overrides: relative to the working directory
    assert str(load_experiment(tmp_path / "cfgs" / "plain.yaml").data.dataset_root) == "data/opv2v-lite"


@pytest.mark.parametrize("name", ["lite-bm2cp", "lite-bm2cp-dair", "full-bm2cp-opv2v", "full-bm2cp-dair"])
def test_packaged_configs_load(name):
    from bm2cp.commands.train import packaged_configs, resolve_config

    if name not in packaged_configs():
        pytest.skip("packaged experiment configs not written yet")
    cfg = load_experiment(resolve_config(name))
    assert cfg.model.name and not cfg.data.root


def test_every_lite_experiment_has_a_dair_lite_twin():
    """Table 1 on both lite datasets: lite-<m> (opv2v-lite) and lite-<m>-dair differ only in their data settings."""
    from bm2cp.commands.train import packaged_configs, resolve_config

    names = set(packaged_configs())
    lite = sorted(n for n in names if n.startswith("lite-") and not n.endswith("-dair"))
    assert len(lite) >= 13
    for name in lite:
        assert f"{name}-dair" in names, f"{name} has no dair-lite twin"
        a, b = load_experiment(resolve_config(name)), load_experiment(resolve_config(f"{name}-dair"))
        assert a.model.name == b.model.name and a.optim == b.optim
        assert b.data.name == "dair-lite" and b.data.cooperative.max_agents == 2
        assert b.model.params["head"]["anchor_size"] == [4.5, 2.0, 1.56]
        assert {k: v for k, v in b.model.params.items() if k not in ("head", "distill")} == \
            {k: v for k, v in a.model.params.items() if k not in ("head", "distill")}
