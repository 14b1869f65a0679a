"""Evaluate a trained detector with another collaboration strategy (``bm2cp eval --fusion NAME``).

Only switches that need no new learned weights are allowed, since the checkpoint holds nothing for them:

- ``no_fusion``: any model; only each sample's ego is encoded and detected (``share = "none"``), nothing is sent.
- ``late``: any model; every agent detects alone with the trained backbone and head, collaborators send
  boxes, the ego merges them by NMS (``share = "boxes"``).
- ``early``: LiDAR-only models; collaborators send raw points cropped to the ego range and the ego detects
  on the merged cloud (``share = "points"``).
- ``max``: intermediate-fusion models; the trained collaborative fusion is replaced by F-Cooper's
  parameter-free element-wise max over agents (communication unchanged).

Anything else (``concat``, ``attention``, ...) needs weights the checkpoint does not have and is refused with
a :class:`~bm2cp.errors.ConfigError` saying so, unless it names the strategy the model already uses.
"""

from __future__ import annotations

from torch import nn

from bm2cp.errors import ConfigError

SWITCHES = ("no_fusion", "late", "early", "max")
_SHARE_OF = {"no_fusion": "none", "late": "boxes", "early": "points"}


def current_strategy(model: nn.Module) -> str:
    """A short name of how a detector collaborates (for messages and result files)."""
    share = getattr(model, "share", None)
    if share == "features":
        return f"features/{type(getattr(model, 'fusion', None)).__name__}"
    return {"none": "no_fusion", "boxes": "late", "points": "early"}.get(str(share), str(share))


def switch_fusion(model: nn.Module, name: str, *, model_name: str) -> str:
    """Change ``model`` in place to collaborate with ``name``; returns a description of the change."""
    if not hasattr(model, "share"):
        raise ConfigError(f"--fusion {name}: model {model_name!r} has no switchable collaboration strategy")
    before = current_strategy(model)
    if name in _SHARE_OF:
        share = _SHARE_OF[name]
        if share == "points" and (getattr(model, "camera_encoder", None) is not None
                                  or getattr(model, "lidar_encoder", None) is None):
            raise ConfigError(f"--fusion early: model {model_name!r} uses cameras; early fusion exchanges LiDAR "
                              "points and is defined for LiDAR-only models")
        model.share = share
        return f"{before} -> {name}"
    if name == "max":
        if model.share != "features" or getattr(model, "fusion", None) is None:
            raise ConfigError(f"--fusion max: model {model_name!r} ({before}) does not fuse intermediate "
                              "features; max fusion needs a model trained with feature sharing")
        from bm2cp.models.fusion.collab import MaxFusion

        if not isinstance(model.fusion, MaxFusion):
            model.fusion = MaxFusion(channels=int(model.fusion.out_channels))
        return f"{before} -> max"
    trained = {"features/MaxFusion": "max", "features/ConcatFusion": "concat",
               "features/AttentionFusion": "attention"}.get(before)
    if name == trained:
        return f"{before} (unchanged)"
    raise ConfigError(f"--fusion {name}: cannot switch model {model_name!r} ({before}) to {name!r} without "
                      f"weights the checkpoint does not have; switchable without retraining: {', '.join(SWITCHES)}")
