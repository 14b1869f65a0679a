from dataclasses import dataclass, field

import pytest

from bm2cp.config import config_from_dict, dump_config, load_config
from bm2cp.errors import ConfigError


@dataclass
class Inner:
    lr: float = 1e-3
    steps: list[int] = field(default_factory=lambda: [10, 20])


@dataclass
class Outer:
    name: str = "x"
    data_dir: str = "data"
    optim: Inner = field(default_factory=Inner)
    fusion: str | None = None


def test_load_resolves_paths_and_overrides(tmp_path):
    (tmp_path / "c.yaml").write_text("name: run\ndata_dir: sub\noptim:\n  lr: 0.01\n")
    cfg = load_config(Outer, tmp_path / "c.yaml", ["optim.steps=[1,2,3]", "fusion=max"])
    assert cfg.name == "run"
    assert cfg.data_dir == str((tmp_path / "sub").resolve())
    assert cfg.optim.lr == 0.01 and cfg.optim.steps == [1, 2, 3]
    assert cfg.fusion == "max"
    dump_config(cfg, tmp_path / "run" / "config.yaml")
    again = load_config(Outer, tmp_path / "run" / "config.yaml")
    assert again == cfg


def test_unknown_key_names_key_and_file(tmp_path):
    (tmp_path / "bad.yaml").write_text("optim:\n  lrr: 0.1\n")
    with pytest.raises(ConfigError, match=r"bad\.yaml.*optim.*lrr"):
        load_config(Outer, tmp_path / "bad.yaml")


def test_wrong_type_names_key():
    with pytest.raises(ConfigError, match=r"optim\.lr"):
        config_from_dict(Outer, {"optim": {"lr": "fast"}}, "cfg.yaml")


def test_corrupt_yaml(tmp_path):
    (tmp_path / "c.yaml").write_text("a: [1, 2\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_config(Outer, tmp_path / "c.yaml")
