"""The packaged lite weights (bm2cp/pretrained) load into the models the current code builds."""

import argparse
from pathlib import Path

import pytest

from bm2cp.commands.demo import add_arguments
from bm2cp.engine.builders import build_model
from bm2cp.engine.checkpoint import load_model_weights, read_model_metadata
from bm2cp.engine.experiment import experiment_from_yaml

PRETRAINED = Path(__file__).resolve().parent.parent / "bm2cp" / "pretrained"
FILES = sorted(PRETRAINED.glob("lite-*.safetensors"))


def test_the_demo_methods_are_packaged():
    parser = argparse.ArgumentParser()
    add_arguments(parser)
    defaults = parser.parse_args([]).pretrained.split(",")
    assert {f.stem for f in FILES} >= {f"lite-{m}" for m in defaults} >= {"lite-no_fusion", "lite-bm2cp"}


@pytest.mark.parametrize("path", FILES, ids=[f.stem for f in FILES])
def test_packaged_weights_load_strictly(path):
    meta = read_model_metadata(path)
    cfg = experiment_from_yaml(meta["config"], f"{path} (stored config)")
    assert f"lite-{cfg.model.name}" == path.stem
    model = build_model(cfg)
    load_model_weights(model, path, model_name=cfg.model.name)  # raises CheckpointError on any key mismatch
    assert sum(p.numel() for p in model.parameters()) > 100_000
