"""Evaluate a trained detector with another collaboration strategy (``bm2cp eval --fusion NAME``).

Only switches that need no new learned weights are allowed, since the checkpoint holds nothing for them:

- ``no_fusion``: any model; only each sample's ego is encoded and detected, nothing is sent.
- ``late``: any model; every agent detects alone with the trained backbone and head, collaborators send
  boxes, the ego merges them by NMS.

  For both, an intermediate-fusion model's maps pass through its trained collaborative fusion with the agent
  alone before the head (:func:`~bm2cp.models.collaboration.fuse_alone`): its head was trained on fused maps
  (an attention fusion's projections and normalisation are not the identity on one agent), and skipping the
  fusion measured 13.50 AP@0.5 for the lite attention weights on the opv2v-lite test split, against 71.6 for
  BM2CP with ``--max-agents 1``.
- ``early``: LiDAR-only models; collaborators send raw points cropped to the ego range and the ego detects
  on the merged cloud.
- ``max``: intermediate-fusion models; the trained collaborative fusion is replaced by F-Cooper's
  parameter-free element-wise max over agents (communication unchanged).

Anything else (``concat``, ``attention``, ...) needs weights the checkpoint does not have and is refused with
a :class:`~bm2cp.errors.ConfigError` saying so, unless it names the fusion the model already uses.

A multi-scale model (``fusion.multiscale``, :mod:`bm2cp.models.multiscale`) switches the same way: alone, each
agent's levels pass through their trained fusions with the agent alone before the deblocks and the head
(:class:`~bm2cp.models.multiscale.MultiScaleNoFusion`, :class:`~bm2cp.models.multiscale.MultiScaleLateFusion`);
``max`` replaces every level's fusion.
"""

from __future__ import annotations

from typing import Callable

from torch import nn

from bm2cp.errors import ConfigError
from bm2cp.models.collaboration import (
    Collaboration, EarlyFusion, FeatureFusion, LateFusion, NoCollaboration,
)
from bm2cp.models.fusion.attention import AttentionFusion
from bm2cp.models.fusion.collab import ConcatFusion, MaxFusion
from bm2cp.models.multiscale import LevelFusions, MultiScaleFeatureFusion, MultiScaleLateFusion, MultiScaleNoFusion

_NEW: dict[str, Callable[..., Collaboration]] = {"no_fusion": NoCollaboration, "late": LateFusion,
                                                "early": EarlyFusion}
SWITCHES = (*_NEW, "max")
# Intermediate fusions a name may keep (``--fusion attention`` on an attention model changes nothing).
_TRAINED = {"max": MaxFusion, "concat": ConcatFusion, "attention": AttentionFusion}


def current_strategy(model: nn.Module) -> str:
    """A short name of how a detector collaborates (for messages and result files)."""
    collaboration = getattr(model, "collaboration", None)
    if isinstance(collaboration, FeatureFusion):
        return f"features/{type(collaboration.fusion).__name__}"
    if isinstance(collaboration, MultiScaleFeatureFusion):
        return f"features-multiscale/{type(collaboration.fusion.levels[0]).__name__}"
    return getattr(collaboration, "name", "unknown")


def _switch_multiscale(model: nn.Module, collaboration: MultiScaleFeatureFusion, name: str, *, model_name: str) -> str:
    before = current_strategy(model)
    levels = list(collaboration.fusion.levels)
    if name in ("no_fusion", "late"):
        model.set_collaboration((MultiScaleNoFusion if name == "no_fusion" else MultiScaleLateFusion)(collaboration))
        return f"{before} -> {name}"
    if name == "early":
        try:
            model.set_collaboration(EarlyFusion())
        except ValueError as exc:
            raise ConfigError(f"--fusion early: model {model_name!r}: {exc}") from None
        return f"{before} -> early"
    if name == "max":
        if not all(isinstance(f, MaxFusion) for f in levels):
            model.set_collaboration(MultiScaleFeatureFusion(
                communication=collaboration.communication,
                fusion=LevelFusions([MaxFusion(channels=int(f.out_channels)) for f in levels]),
                confidence_input=collaboration.confidence_input, shortcut=collaboration.shortcut))
        return f"{before} -> max"
    if name in _TRAINED and all(type(f) is _TRAINED[name] for f in levels):
        return f"{before} (unchanged)"
    raise ConfigError(f"--fusion {name}: cannot switch model {model_name!r} ({before}) to {name!r} without "
                      f"weights the checkpoint does not have; switchable without retraining: {', '.join(SWITCHES)}")


def switch_fusion(model: nn.Module, name: str, *, model_name: str) -> str:
    """Change ``model`` in place to collaborate with ``name``; returns a description of the change."""
    collaboration = getattr(model, "collaboration", None)
    if not isinstance(collaboration, Collaboration):
        raise ConfigError(f"--fusion {name}: model {model_name!r} has no switchable collaboration strategy")
    if isinstance(collaboration, MultiScaleFeatureFusion):
        return _switch_multiscale(model, collaboration, name, model_name=model_name)
    before = current_strategy(model)
    if name in _NEW:
        kwargs = {}
        if name != "early" and isinstance(collaboration, FeatureFusion):
            kwargs = {"alone": collaboration.fusion}
        try:
            model.set_collaboration(_NEW[name](**kwargs))
        except ValueError as exc:
            raise ConfigError(f"--fusion {name}: model {model_name!r}: {exc}") from None
        return f"{before} -> {name}"
    is_features = isinstance(collaboration, FeatureFusion)
    if name == "max":
        if not is_features:
            raise ConfigError(f"--fusion max: model {model_name!r} ({before}) does not fuse intermediate "
                              "features; max fusion needs a model trained with feature sharing")
        if not isinstance(collaboration.fusion, MaxFusion):
            model.set_collaboration(FeatureFusion(
                communication=collaboration.communication, fusion=MaxFusion(channels=int(collaboration.fusion.out_channels)),
                confidence_input=collaboration.confidence_input))
        return f"{before} -> max"
    if is_features and name in _TRAINED and type(collaboration.fusion) is _TRAINED[name]:
        return f"{before} (unchanged)"
    raise ConfigError(f"--fusion {name}: cannot switch model {model_name!r} ({before}) to {name!r} without "
                      f"weights the checkpoint does not have; switchable without retraining: {', '.join(SWITCHES)}")
