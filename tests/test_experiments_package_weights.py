"""experiments/package_weights.py: the operating point chosen on validation is stored in the packaged weights'
config, the weights are copied unchanged, and nothing is written over an existing file or for an override that
changes the architecture."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest
import yaml
from safetensors.torch import load_file

from bm2cp.engine.checkpoint import read_model_metadata

ROOT = Path(__file__).resolve().parents[1]
SOURCE = ROOT / "bm2cp" / "pretrained" / "lite-where2comm.safetensors"
_SPEC = importlib.util.spec_from_file_location("package_weights", ROOT / "experiments" / "package_weights.py")
package_weights = importlib.util.module_from_spec(_SPEC)
_SPEC.loader.exec_module(package_weights)

pytestmark = pytest.mark.skipif(not SOURCE.is_file(), reason="packaged weights not present")


def test_operating_point_stored_weights_unchanged(tmp_path):
    chosen = tmp_path / "chosen.yaml"
    chosen.write_text(yaml.safe_dump({"key": "model.params.comm.threshold", "value": 0.2, "val_ap@0.5": 0.8}))
    out = tmp_path / "w.safetensors"
    assert package_weights.main([str(SOURCE), str(out), "--operating-point", str(chosen)]) == 0
    meta = read_model_metadata(out)
    assert yaml.safe_load(meta["config"])["model"]["params"]["comm"]["threshold"] == 0.2
    assert meta["operating_point"] == "model.params.comm.threshold=0.2" and meta["model"] == "where2comm"
    got, want = load_file(str(out)), load_file(str(SOURCE))
    assert got.keys() == want.keys() and all(got[k].equal(want[k]) for k in want)
    with pytest.raises(SystemExit):  # never over an existing file
        package_weights.main([str(SOURCE), str(out)])


def test_an_override_that_changes_the_model_writes_nothing(tmp_path, capsys):
    out = tmp_path / "w.safetensors"
    assert package_weights.main([str(SOURCE), str(out), "model.params.backbone.shrink_channels=8"]) == 2
    assert "package_weights: error:" in capsys.readouterr().err and not out.exists()
