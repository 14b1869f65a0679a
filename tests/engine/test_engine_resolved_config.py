"""A run stores its model's complete settings: a later preset change does not change what it rebuilds."""

from __future__ import annotations

import shutil

import pytest
import torch
import yaml

import bm2cp.models.bm2cp_config as bm2cp_config_module
import bm2cp.models.config as config_module
from bm2cp.engine.experiment import experiment_from_yaml, load_experiment, resolved_yaml
from bm2cp.models.zoo import build_model, resolved_params
from bm2cp.commands.train import resolve_config


def _edit_presets(tmp_path, monkeypatch) -> None:
    """Copy the model presets and change a setting of each, as a later release might."""
    presets = tmp_path / "models"
    shutil.copytree(config_module.CONFIG_DIR, presets)
    for name in ("pointpillars_lite.yaml", "bm2cp_lite.yaml"):
        data = yaml.safe_load((presets / name).read_text())
        if "head" in data:
            data["head"]["score_threshold"] = 0.45
        if "preference" in data:
            data["preference"]["lidar_threshold"] = 0.9
        (presets / name).write_text(yaml.safe_dump(data))
    monkeypatch.setattr(config_module, "CONFIG_DIR", presets)
    monkeypatch.setattr(bm2cp_config_module, "CONFIG_DIR", presets)


@pytest.mark.parametrize("method", ["attention", "bm2cp"])
def test_stored_config_rebuilds_the_same_model_after_a_preset_change(method, tmp_path, monkeypatch) -> None:
    cfg = load_experiment(resolve_config(f"lite-{method}"))
    stored = resolved_yaml(cfg)
    params = yaml.safe_load(stored)["model"]["params"]
    assert params == resolved_params(method, cfg.model.params) and len(params) > 5  # every section, not {scale}
    before = resolved_params(method, params)
    torch.manual_seed(0)
    weights = build_model(method, params).state_dict()

    _edit_presets(tmp_path, monkeypatch)
    assert resolved_params(method, cfg.model.params) != before  # the preset change is real
    rebuilt = experiment_from_yaml(stored, "stored config")
    assert resolved_params(method, rebuilt.model.params) == before
    torch.manual_seed(0)
    again = build_model(method, rebuilt.model.params).state_dict()
    assert list(again) == list(weights) and all(torch.equal(again[k], weights[k]) for k in weights)
    head = build_model(method, rebuilt.model.params).head
    assert head.score_threshold == before["head"]["score_threshold"] != 0.45


def test_data_range_must_be_the_model_grid() -> None:
    from bm2cp.engine.builders import build_model as build_from_config
    from bm2cp.errors import ConfigError

    cfg = load_experiment(resolve_config("lite-attention"), ["data.cooperative.pc_range=[-40,-25.6,-3,40,25.6,1]"])
    with pytest.raises(ConfigError, match=r"data.cooperative.pc_range .* is not the model's grid range"):
        build_from_config(cfg)
    cfg = load_experiment(resolve_config("lite-attention"), ["data.cooperative.pc_range=[-40,-25.6,-3,40,25.6,1]",
                                                             "model.params.grid.pc_range=[-40,-25.6,-3,40,25.6,1]"])
    assert tuple(build_from_config(cfg).head.grid.pc_range) == (-40, -25.6, -3, 40, 25.6, 1)


def test_eval_flags_are_aliases_of_config_overrides() -> None:
    from pathlib import Path

    from bm2cp.engine.evaluate import EvalRequest, flag_overrides
    from bm2cp.engine.experiment import resolved_yaml

    stored = {"config": resolved_yaml(load_experiment(resolve_config("lite-bm2cp")))}
    from bm2cp.engine.evaluate import evaluation_config

    by_flags = evaluation_config(EvalRequest(path=Path("x"), noise_std=0.4, sensors="ego=camera,nearby=lidar",
                                             max_agents=3, max_cameras=2, batch_size=1, global_sort=False),
                                 stored, "run")
    by_keys = evaluation_config(EvalRequest(path=Path("x"), overrides=[
        "data.cooperative.noise_xy_std=0.4", "data.cooperative.noise_yaw_std=0.4",
        "data.cooperative.sensors=ego=camera,nearby=lidar", "data.cooperative.max_agents=3",
        "data.cooperative.max_cameras=2", "optim.batch_size=1"], global_sort=False), stored, "run")
    assert by_flags == by_keys and by_flags.data.cooperative.max_cameras == 2 and not by_flags.eval.global_sort
    assert "data.cooperative.noise_xy_std=0.4" in flag_overrides(EvalRequest(path=Path("x"), noise_std=0.4))
