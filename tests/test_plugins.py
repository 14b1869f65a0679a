"""Code from outside the package (bm2cp.plugins): imports: and --import, bm2cp.methods entry points, and the
modules a resolved config keeps so that a checkpoint names the code it needs."""

from __future__ import annotations

import sys
import textwrap
from pathlib import Path

import pytest
import yaml

import bm2cp.plugins as plugins
from bm2cp.cli import main
from bm2cp.config import config_from_dict
from bm2cp.engine.experiment import ExperimentConfig, experiment_from_yaml, load_experiment, resolved_yaml
from bm2cp.errors import ConfigError


@pytest.fixture
def registries(monkeypatch):
    """The zoo, the part registries and the loaded entry points as they are, restored after the test."""
    import bm2cp.models.zoo as zoo
    from bm2cp.models.registry import REGISTRIES

    zoo.available_models()  # bm2cp's own builder modules imported before the copy
    for registry in REGISTRIES:
        monkeypatch.setattr(registry, "_parts", dict(registry._parts))
    for name in ("_BUILDERS", "_RESOLVERS", "_PROVIDERS"):
        monkeypatch.setattr(zoo, name, dict(getattr(zoo, name)))
    monkeypatch.setattr(plugins, "_loaded_entry_points", set())


def write_module(folder: Path, name: str, body: str) -> None:
    (folder / f"{name}.py").write_text(textwrap.dedent(body))


PLUGIN = """
    from bm2cp.models.fusion.collab import MaxFusion
    from bm2cp.models.registry import COLLAB_FUSIONS
    from bm2cp.models.zoo import feature_fusion, pointpillars, register


    @COLLAB_FUSIONS.register("{name}_fusion", multiscale=True)
    def fusion(cfg, *, channels):
        return MaxFusion(channels=channels)


    @register("{name}_method")
    def method(params):
        return pointpillars(params, collaborate=feature_fusion("dense", "{name}_fusion"))
"""


def write_dist(site: Path, dist: str, entry: str) -> None:
    info = site / f"{dist}-0.1.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {dist}\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text(f"[{plugins.ENTRY_POINT_GROUP}]\n{entry}\n")


def test_imports_are_module_names_and_a_missing_one_is_one_line_naming_it(tmp_path, monkeypatch):
    with pytest.raises(ConfigError, match=r"<t>: imports\[1\]: 'not a module' is not a module name"):
        config_from_dict(ExperimentConfig, {"imports": ["json", "not a module"]}, "<t>")
    path = tmp_path / "exp.yaml"
    path.write_text("imports: [json, no_such_module_xyz.fusion]\n")
    with pytest.raises(ConfigError) as info:
        load_experiment(path)
    message = str(info.value)
    assert message == (f"{path}: imports[1]: cannot import module 'no_such_module_xyz.fusion': no module named "
                       "'no_such_module_xyz' (install the package that provides it, or put its folder on PYTHONPATH)")
    monkeypatch.syspath_prepend(str(tmp_path))
    write_module(tmp_path, "plugin_that_breaks", "import no_such_dependency_xyz\n")
    write_module(tmp_path, "plugin_that_raises", "raise RuntimeError('bad\\nplugin')\n")
    with pytest.raises(ConfigError, match="module 'plugin_that_breaks' failed to import: No module named"):
        plugins.import_modules(["plugin_that_breaks"], where="imports")
    with pytest.raises(ConfigError) as info:
        plugins.import_modules(["plugin_that_raises"], where="--import")
    assert str(info.value) == "--import[0]: module 'plugin_that_raises' failed to import (RuntimeError: bad plugin)"


def test_a_config_imports_its_modules_and_the_resolved_config_keeps_them(tmp_path, monkeypatch, registries):
    monkeypatch.syspath_prepend(str(tmp_path))
    write_module(tmp_path, "plugin_by_imports", PLUGIN.format(name="by_imports"))
    path = tmp_path / "exp.yaml"
    path.write_text("base: 'bm2cp:lite-attention'\nimports: [plugin_by_imports]\nmodel: {name: by_imports_method}\n")
    cfg = load_experiment(path)
    stored = yaml.safe_load(resolved_yaml(cfg))
    assert stored["imports"] == ["plugin_by_imports"] and stored["model"]["name"] == "by_imports_method"
    # BM2CP with the plugin's fusion: the resolved config names the module though the experiment does not.
    bm2cp = load_experiment(path, ["imports=[]", "model.name=bm2cp", "model.params.collab.strategy=by_imports_fusion"])
    assert yaml.safe_load(resolved_yaml(bm2cp))["imports"] == ["plugin_by_imports"]
    # A stored config imports its modules when it is read back (a checkpoint's, in eval / replay / agents).
    del sys.modules["plugin_by_imports"]
    experiment_from_yaml(resolved_yaml(cfg), "<stored>")
    assert "plugin_by_imports" in sys.modules
    monkeypatch.setattr(sys, "path", [p for p in sys.path if p != str(tmp_path)])
    del sys.modules["plugin_by_imports"]
    with pytest.raises(ConfigError, match=r"<stored>: imports\[0\]: cannot import module 'plugin_by_imports'"):
        experiment_from_yaml(resolved_yaml(cfg), "<stored>")


def test_entry_points_are_loaded_when_a_name_is_not_found(tmp_path, monkeypatch, registries):
    from bm2cp.models.registry import COLLAB_FUSIONS
    from bm2cp.models.zoo import is_registered

    assert not is_registered("by_entry_method")
    monkeypatch.syspath_prepend(str(tmp_path))
    write_module(tmp_path, "plugin_by_entry", PLUGIN.format(name="by_entry"))
    write_dist(tmp_path, "plugin_by_entry", "by_entry = plugin_by_entry")
    assert is_registered("by_entry_method") and "by_entry_fusion" in COLLAB_FUSIONS
    assert plugins.load_entry_points() == []  # loaded once
    assert plugins.providers("by_entry_method", {}) == ["plugin_by_entry"]


def test_a_broken_entry_point_is_one_line_naming_it_and_its_distribution(tmp_path, monkeypatch, registries):
    from bm2cp.models.zoo import is_registered

    monkeypatch.syspath_prepend(str(tmp_path))
    write_dist(tmp_path, "broken_dist_xyz", "broken = broken_module_xyz")
    with pytest.raises(ConfigError) as info:
        is_registered("anything_not_registered")
    assert str(info.value).startswith("entry point broken = broken_module_xyz (group bm2cp.methods, distribution "
                                      "broken_dist_xyz): cannot import module 'broken_module_xyz'")


def test_the_commands_take_import_and_fail_in_one_line_on_a_missing_module(capsys):
    for argv in (["train", "lite-no_fusion", "--import", "no_such_module_xyz"],
                 ["eval", "bm2cp/pretrained/lite-no_fusion.safetensors", "--import", "no_such_module_xyz"],
                 ["replay", "bm2cp/pretrained/lite-no_fusion.safetensors", "--import", "no_such_module_xyz"]):
        assert main(argv) == 2
        err = capsys.readouterr().err.strip()
        assert err == (f"bm2cp {argv[0]}: error: --import[0]: cannot import module 'no_such_module_xyz': no module "
                       "named 'no_such_module_xyz' (install the package that provides it, or put its folder on "
                       "PYTHONPATH)")


def test_a_packaged_experiment_can_be_the_base_of_an_outside_config(tmp_path):
    path = tmp_path / "exp.yaml"
    path.write_text("base: 'bm2cp:lite-bm2cp'\nname: mine\nmodel: {params: {collab: {strategy: max}}}\n")
    cfg = load_experiment(path)
    assert (cfg.name, cfg.model.name, cfg.model.params["collab"], cfg.optim.epochs) == ("mine", "bm2cp",
                                                                                        {"strategy": "max"}, 12)
    for bad in ("bm2cp:../../etc/passwd", "bm2cp:no-such-experiment"):
        path.write_text(f"base: '{bad}'\n")
        with pytest.raises(ConfigError, match="is not a packaged experiment"):
            load_experiment(path)
