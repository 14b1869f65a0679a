"""The public Python API (bm2cp.api) and its example script, examples/quickstart.py."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from bm2cp import api
from bm2cp.errors import BM2CPError

REPO = Path(__file__).resolve().parents[1]


def test_packaged_names_and_models_are_listed():
    assert "lite-no_fusion" in api.pretrained() and "lite-bm2cp" in api.experiments()
    assert {"bm2cp", "no_fusion", "attention"} <= set(api.available_models())
    assert api.pretrained_weights("lite-no_fusion").is_file()


def test_packaged_weights_load_into_the_model_of_their_stored_config():
    loaded = api.load_model("lite-no_fusion")
    assert loaded.config.model.name == "no_fusion" and not loaded.model.training
    assert loaded.weights == api.pretrained_weights("lite-no_fusion")
    rng = torch.get_rng_state()
    fresh = api.build_model("lite-no_fusion")
    assert torch.equal(torch.get_rng_state(), rng)  # the caller's random stream is left alone
    assert set(fresh.state_dict()) == set(loaded.model.state_dict())
    assert torch.equal(api.build_model("lite-no_fusion").head.cls.weight, fresh.head.cls.weight)  # run.seed


def test_bad_input_raises_one_line_errors():
    with pytest.raises(BM2CPError, match="no such config file, and not a packaged experiment"):
        api.experiment("lite-no-such-method")
    with pytest.raises(BM2CPError, match="no such run folder or checkpoint"):
        api.load_model("runs/no-such-run")
    with pytest.raises(BM2CPError, match=r"--import\[0\]: cannot import module 'no_such_module_xyz'"):
        api.experiment("lite-no_fusion", imports=["no_such_module_xyz"])


@pytest.mark.slow
def test_the_quickstart_example_runs(tmp_path):
    env = {**os.environ, "OMP_NUM_THREADS": "1", "PYTHONPATH": str(REPO)}
    out = subprocess.run([sys.executable, str(REPO / "examples" / "quickstart.py"), "--out", str(tmp_path / "qs"),
                          "--scenarios", "train=1,validate=1,test=1", "--frames", "3", "--steps", "1"],
                         cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr[-3000:]
    assert "attention: AP@0.5" in out.stdout and "after 1 steps" in out.stdout
    assert (tmp_path / "qs" / "eval" / "no_fusion.yaml").is_file()
    assert (tmp_path / "qs" / "runs" / "attention" / "eval" / "test.yaml").is_file()
