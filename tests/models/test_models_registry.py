"""The named parts (bm2cp.models.registry): BM2CP composed with another fusion, a fusion registered from outside
the package plugging into BM2CP and into a method of its own, and the checks that refuse what does not fit."""

from __future__ import annotations

import copy

import pytest
import torch

from bm2cp.errors import ConfigError
from bm2cp.models.config import merge_params
from bm2cp.models.fusion.collab import pad_agents
from bm2cp.models.parts import CollabFusion
from bm2cp.models.registry import COLLAB_FUSIONS, COMMUNICATIONS, MODAL_FUSIONS, Registry
from bm2cp.models.zoo import build_model, feature_fusion, pointpillars, register
from bm2cp.plugins import providers

from models_synth import TINY, add_front_cameras

BM2CP_TINY = merge_params(copy.deepcopy(TINY), {"camera": {"widths": [8, 16, 16], "head_channels": 16, "num_bins": 12},
                                                "modal": {"token_grid": [4, 8]}})


class MeanFusion(CollabFusion):
    """The mean of the maps holding data at a cell, through a learned 1x1 conv."""

    def __init__(self, *, channels: int) -> None:
        super().__init__()
        self.out_channels = channels
        self.mix = torch.nn.Conv2d(channels, channels, 1)

    def forward(self, features, mask, record_len):
        x, m = pad_agents(features, mask, record_len)
        return self.mix((x * m).sum(1) / m.sum(1).clamp(min=1.0))


@pytest.fixture
def own_parts(monkeypatch):
    """The registries and the zoo as they are, restored after the test (its registrations stay in it)."""
    import bm2cp.models.zoo as zoo

    zoo.available_models()  # bm2cp's own builder modules imported before the copy
    for registry in (COLLAB_FUSIONS, COMMUNICATIONS, MODAL_FUSIONS):
        monkeypatch.setattr(registry, "_parts", dict(registry._parts))
    for name in ("_BUILDERS", "_RESOLVERS", "_PROVIDERS"):
        monkeypatch.setattr(zoo, name, dict(getattr(zoo, name)))


def _train_step(model, batch) -> None:
    model.train()
    loss = model.loss(model(batch), batch)
    assert torch.isfinite(loss.total)
    loss.total.backward()


def test_the_built_in_parts_are_registered():
    fusions = {"attention", "max", "concat", "v2vnet", "cobevt", "v2xvit", "disconet", "when2com"}
    assert fusions <= set(COLLAB_FUSIONS.names())
    assert {"dense", "occupied", "where2comm", "when2com"} <= set(COMMUNICATIONS.names())
    assert {"biased", "equal", "none"} <= set(MODAL_FUSIONS.names())


@pytest.mark.parametrize("fusion", ["v2vnet", "disconet"])
def test_bm2cps_camera_branch_runs_with_another_methods_fusion(fusion, tiny_batch):
    torch.manual_seed(0)
    model = build_model("bm2cp", merge_params(BM2CP_TINY, {"collab": {"strategy": fusion}}))
    assert type(model.collaboration.fusion) is type(build_model(fusion, TINY).collaboration.fusion)
    assert model.camera_encoder is not None
    _train_step(model, add_front_cameras(tiny_batch))


def test_a_fusion_of_another_package_plugs_into_bm2cp_and_into_a_method_of_its_own(own_parts, tiny_batch):
    @COLLAB_FUSIONS.register("mean_test", multiscale=True)
    def mean_test(cfg, *, channels):
        return MeanFusion(channels=channels)

    @register("lidar_mean_test")
    def lidar_mean_test(params):
        return pointpillars(params, collaborate=feature_fusion("dense", "mean_test"))

    torch.manual_seed(0)
    ours = build_model("bm2cp", merge_params(BM2CP_TINY, {"collab": {"strategy": "mean_test"}}))
    assert isinstance(ours.collaboration.fusion, MeanFusion)
    _train_step(ours, add_front_cameras(tiny_batch))
    multiscale = build_model("bm2cp", merge_params(BM2CP_TINY, {"collab": {"strategy": "mean_test"},
                                                                "fusion": {"multiscale": True},
                                                                "backbone": {"shrink_channels": 24}}))
    assert all(isinstance(f, MeanFusion) for f in multiscale.collaboration.fusion.levels)
    lidar = build_model("lidar_mean_test", TINY)
    assert isinstance(lidar.collaboration.fusion, MeanFusion)
    _train_step(lidar, tiny_batch)
    # A run of either names the module that registered the part (and the method) in its resolved config.
    from bm2cp.models.zoo import resolved_params

    here = MeanFusion.__module__
    assert providers("bm2cp", resolved_params("bm2cp", {"collab": {"strategy": "mean_test"}})) == [here]
    assert providers("lidar_mean_test", resolved_params("lidar_mean_test", {})) == [here]
    assert providers("bm2cp", resolved_params("bm2cp", {})) == []


def test_names_and_forms_that_do_not_fit_are_config_errors_naming_the_key(own_parts):
    with pytest.raises(ConfigError, match=r"collab.strategy: unknown collaborative fusion 'nope'; registered: \["):
        build_model("bm2cp", {"collab": {"strategy": "nope"}})
    with pytest.raises(ConfigError, match=r"modal.strategy: unknown modal fusion 'nope'"):
        build_model("bm2cp", {"modal": {"strategy": "nope"}})
    with pytest.raises(ConfigError, match="'when2com' fusion reads the outputs of the 'when2com' communication"):
        build_model("bm2cp", {"collab": {"strategy": "when2com"}})
    with pytest.raises(ConfigError, match="fusion.multiscale: the 'v2vnet' fusion has no multi-scale form"):
        build_model("bm2cp", {"collab": {"strategy": "v2vnet"}, "fusion": {"multiscale": True}})

    @register("bad_comm_test")
    def bad_comm_test(params):
        return pointpillars(params, collaborate=feature_fusion("smoke_signals", "max"))

    with pytest.raises(ConfigError, match="communication: unknown communication 'smoke_signals'"):
        build_model("bad_comm_test", TINY)


def test_a_name_registers_one_factory():
    registry: Registry = Registry(kind="test part")

    def one(cfg, *, channels):
        return None

    registry.register("a")(one)
    registry.register("a")(one)  # the same factory again (a module imported twice): fine
    with pytest.raises(ValueError, match="registered twice"):
        registry.register("a")(lambda cfg, *, channels: None)
    assert registry.provider("a") == __name__ and registry.provider("b") is None and "a" in registry
