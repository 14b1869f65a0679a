"""The smallest inputs the fuzz suite found breaking a reader, one regression test each."""

from __future__ import annotations

import time

import pytest

from bm2cp.config import config_from_dict, parse_override, read_yaml_mapping
from bm2cp.data.io import read_yaml, write_yaml
from bm2cp.engine.experiment import ExperimentConfig
from bm2cp.errors import BM2CPError

@pytest.mark.parametrize("text", ["a: !!timestamp x\n", "a: !!bool maybe\n"])
def test_dataset_yaml_with_a_bad_standard_tag(tmp_path, text):
    (tmp_path / "frame.yaml").write_text(text)
    with pytest.raises(BM2CPError):
        read_yaml(tmp_path / "frame.yaml")


@pytest.mark.parametrize("text", ["a: !!int 1.5\n", "a: !!float x\n", "a: !!timestamp x\n", "a: !!bool maybe\n"])
def test_config_yaml_with_a_bad_standard_tag(tmp_path, text):
    (tmp_path / "exp.yaml").write_text(text)
    with pytest.raises(BM2CPError):
        read_yaml_mapping(tmp_path / "exp.yaml")


def test_yaml_string_that_looks_like_a_float_round_trips(tmp_path):
    write_yaml(tmp_path / "a.yaml", {"name": "1e5"})
    assert read_yaml(tmp_path / "a.yaml") == {"name": "1e5"}


@pytest.mark.parametrize("text", ["a=!!int 1.5", "a=!!float x", "a=!!timestamp x", "a=!!bool maybe",
                                  "a=" + "9" * 5000, "a=" + "[" * 1000])
def test_override_with_a_bad_value(text):
    start = time.process_time()
    with pytest.raises(BM2CPError):
        parse_override(text)
    assert time.process_time() - start < 0.5  # `a=` + "[" * 3000 takes 3-4 s of CPU before its RecursionError


def test_documented_override_optim_lr_1e_3():
    assert config_from_dict(ExperimentConfig, {}, "<cli>", ["optim.lr=1e-3"]).optim.lr == 1e-3
