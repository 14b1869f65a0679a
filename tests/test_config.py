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


@pytest.mark.parametrize("override", ["optim.lr=.nan", "optim.lr=.inf", "optim.lr=-.inf", "optim.lr=1.0e+400"])
def test_non_finite_floats_name_the_key(override):
    with pytest.raises(ConfigError, match=r"cfg\.yaml: optim\.lr: expected a finite number"):
        config_from_dict(Outer, {}, "cfg.yaml", [override])


def test_integers_must_fit_64_bits_and_messages_stay_short():
    @dataclass
    class Counts:
        n: int = 0

    with pytest.raises(ConfigError, match=r"n: an integer of about 401 digits does not fit a 64-bit integer"):
        config_from_dict(Counts, {"n": 10**400}, "c.yaml")
    with pytest.raises(ConfigError) as info:
        config_from_dict(Outer, {"optim": {"lr": list(range(10**5))}}, "c.yaml")
    assert len(str(info.value)) < 200


def test_yaml_error_is_one_line(tmp_path):
    (tmp_path / "c.yaml").write_text("optim:\n  lr: [1, 2\n  steps: {a\n")
    with pytest.raises(ConfigError, match=r"c\.yaml: not valid YAML \(.* at line \d+, column \d+\)") as info:
        load_config(Outer, tmp_path / "c.yaml")
    assert "\n" not in str(info.value)
    with pytest.raises(ConfigError, match="not valid YAML") as info:
        config_from_dict(Outer, {}, "c.yaml", ["optim.steps=[1, 2"])
    assert "\n" not in str(info.value)


def test_alias_bomb_and_deep_nesting_are_refused_in_bounded_time(tmp_path):
    import time

    lines = ["a0: &a0 [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]"]
    lines += [f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 10)}]" for i in range(1, 10)]  # 10**10 values
    (tmp_path / "bomb.yaml").write_text("\n".join(lines) + "\n")
    start = time.process_time()
    with pytest.raises(ConfigError, match=r"bomb\.yaml: expands to more than \d+ values"):
        load_config(Outer, tmp_path / "bomb.yaml")
    with pytest.raises(ConfigError, match="not valid YAML|nested more than"):
        config_from_dict(Outer, {}, "c.yaml", ["optim.steps=" + "[" * 5000])
    with pytest.raises(ConfigError, match="nested more than"):
        config_from_dict(Outer, {}, "c.yaml", ["optim.steps=" + "[" * 40 + "]" * 40])
    assert time.process_time() - start < 1.0


@pytest.mark.parametrize("override", ["fusion=!!bool maybe", "fusion=!!int 1e400", "fusion=!!timestamp x",
                                      "fusion=" + "9" * 5000, "name=x\udc80y"])
def test_values_yaml_cannot_build_are_one_line_errors(override):
    with pytest.raises(ConfigError) as info:
        config_from_dict(Outer, {}, "c.yaml", [override])
    assert "\n" not in str(info.value) and len(str(info.value)) < 300


def test_config_file_not_utf8(tmp_path):
    (tmp_path / "c.yaml").write_bytes(b"name: \xff\xfe\n")
    with pytest.raises(ConfigError, match=r"c\.yaml: not UTF-8"):
        load_config(Outer, tmp_path / "c.yaml")


def test_overrides_leave_the_given_mapping_unchanged():
    base = {"optim": {"lr": 0.5}}
    assert config_from_dict(Outer, base, "c.yaml", ["optim.lr=0.25"]).optim.lr == 0.25
    assert base == {"optim": {"lr": 0.5}}


def test_base_files_merge_under_the_leaf_and_cycles_are_refused(tmp_path):
    from bm2cp.config import read_config_file

    (tmp_path / "base").mkdir()
    (tmp_path / "base" / "common.yaml").write_text("optim: {lr: 0.002, epochs: 12}\nrun: {seed: 1}\n")
    (tmp_path / "leaf.yaml").write_text("base: base/common.yaml\noptim: {epochs: 6}\nname: leaf\n")
    assert read_config_file(tmp_path / "leaf.yaml") == {"optim": {"lr": 0.002, "epochs": 6}, "run": {"seed": 1},
                                                         "name": "leaf"}
    (tmp_path / "a.yaml").write_text("base: b.yaml\n")
    (tmp_path / "b.yaml").write_text("base: a.yaml\n")
    with pytest.raises(ConfigError, match="levels of base files"):
        read_config_file(tmp_path / "a.yaml")
    (tmp_path / "c.yaml").write_text("base: [x]\n")
    with pytest.raises(ConfigError, match="base: expected the path"):
        read_config_file(tmp_path / "c.yaml")
    (tmp_path / "d.yaml").write_text("base: missing.yaml\n")
    with pytest.raises(ConfigError, match="missing.yaml: cannot read config"):
        read_config_file(tmp_path / "d.yaml")
