"""The packaged lite weights (bm2cp/pretrained): they load into the models the current code builds, they are the
files their manifest records (sha256, experiment, commit, the source of each test AP), and one of them reaches
the manifest's AP floor on freshly simulated data, which the weights of other methods and random weights do
not."""

import argparse
import hashlib
from pathlib import Path

import pytest
import torch
import yaml

from bm2cp.commands.demo import add_arguments
from bm2cp.commands.train import packaged_configs, resolve_config
from bm2cp.engine.builders import build_model
from bm2cp.engine.checkpoint import load_model_weights, read_model_metadata
from bm2cp.engine.experiment import experiment_from_yaml
from bm2cp.pretrained import MANIFEST, manifest, weights_path
from bm2cp.pretrained.check import check_config, check_settings, packaged_ap, simulate_split, split_ap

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


REPO = PRETRAINED.parent.parent


def _sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def test_the_manifest_holds_every_packaged_file_with_its_sha256():
    weights = manifest()["weights"]
    assert sorted(weights) == [f.name for f in FILES]
    for path in FILES:
        record = weights[path.name]
        assert record["bytes"] == path.stat().st_size, path.name
        assert record["sha256"] == _sha256(path), f"{path.name}: not the file the manifest records"


def test_the_manifest_names_experiment_commit_data_and_the_source_of_each_figure():
    m = manifest()
    assert "--preset opv2v-lite" in m["data"]["simulate"]
    for name, record in m["weights"].items():
        meta = read_model_metadata(PRETRAINED / name)
        assert record["experiment"] in packaged_configs() and record["model"] == meta["model"]
        assert (record["epochs"], record["steps"]) == (int(meta["epoch"]), int(meta["step"]))
        assert len(record["trained_with_commit"]) == 40
        source = REPO / record["test_ap_source"]
        if not source.is_file():  # an installed package without the repository's experiments/
            continue
        result = yaml.safe_load(source.read_text())
        assert result["model"] == record["model"] and result["split"] == "test"
        assert record["test_ap"] == {k: round(100 * v, 2) for k, v in result["ap"].items()}


# The fresh-data accuracy check: lite-no_fusion on a split simulated now must reach the manifest's floor; the
# weights of the other methods that load into its model, and random weights, must not.
CHECK = check_settings(manifest())


@pytest.fixture(scope="module")
def fresh_split(tmp_path_factory) -> Path:
    return simulate_split(tmp_path_factory.mktemp("fresh") / "data", CHECK)


def test_a_packaged_model_reaches_its_recorded_ap_floor_on_freshly_simulated_data(fresh_split):
    ap = packaged_ap(CHECK, fresh_split)
    assert ap >= CHECK["ap_floor"], (f"{CHECK['weights']}: AP@{CHECK['iou']} {ap:.2f} on a fresh split, below the "
                                     f"floor {CHECK['ap_floor']} of {MANIFEST}")


def _model_with(tensors, cfg):
    torch.manual_seed(0)
    model = build_model(cfg)
    if tensors is not None:
        model.load_state_dict(tensors, strict=True)
    return model


@pytest.mark.parametrize("other", ["lite-early", "lite-max", "random"])
def test_the_floor_rejects_swapped_and_random_weights(fresh_split, other):
    from safetensors.torch import load_file

    cfg = check_config(CHECK, fresh_split)
    tensors = None
    if other != "random":  # early's file has the no_fusion keys; F-Cooper's names its backbone ego_backbone
        packaged = load_file(str(weights_path(other)))
        tensors = {k.replace("ego_backbone.", "backbone.", 1): v for k, v in packaged.items()}
    ap = 100 * split_ap(_model_with(tensors, cfg), cfg, CHECK["split"])[float(CHECK["iou"])]
    assert ap < CHECK["ap_floor"], f"{other} weights reach AP {ap:.2f}, the floor {CHECK['ap_floor']} lets them pass"


def test_another_methods_file_in_place_of_the_packaged_one_does_not_load(fresh_split):
    from bm2cp.errors import CheckpointError

    with pytest.raises(CheckpointError, match="does not fit the model"):
        packaged_ap(CHECK, fresh_split, weights=weights_path("lite-attention"))


def test_the_demo_fine_tunes_the_packaged_architecture(tmp_path):
    """The demo trains the experiment stored in the packaged weights (today's lite-bm2cp has a wider image trunk,
    which the packaged file does not fit)."""
    from bm2cp.commands.demo import _packaged_config
    from bm2cp.engine.experiment import load_experiment
    from bm2cp.errors import CheckpointError

    path = PRETRAINED / "lite-bm2cp.safetensors"
    cfg = load_experiment(_packaged_config(path, tmp_path / "configs"))
    load_model_weights(build_model(cfg), path, model_name=cfg.model.name)  # fits strictly
    today = load_experiment(resolve_config("lite-bm2cp"))
    with pytest.raises(CheckpointError):
        load_model_weights(build_model(today), path, model_name=today.model.name)
