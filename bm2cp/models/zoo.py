"""Named model builders: every method is a composition of shared parts.

``@register("name")`` marks a builder ``fn(params: dict) -> nn.Module``; ``build_model(name, params)`` calls it.
Builders of this module are the LiDAR baselines on PointPillars (``params``: ``scale`` = ``lite`` | ``full``
plus overrides of :class:`~bm2cp.models.config.DetectorConfig`). Builders in other modules of
``bm2cp.models`` named ``bm2cp_*`` (BM2CP and its variants) register themselves the same way and are
imported on the first lookup. Builders of other packages register themselves the same way, in a module an
experiment imports or a ``bm2cp.methods`` entry point names (:mod:`bm2cp.plugins`); the intermediate-fusion
methods are compositions of the named parts of :mod:`bm2cp.models.registry` (:func:`feature_fusion`), which a
builder of another package can compose too.

Methods here: ``no_fusion``, ``late``, ``early``, ``fcooper`` (alias ``max``), ``concat``, ``attention``,
``where2comm``, ``v2vnet``, ``cobevt``, ``disconet``, ``when2com``, ``v2xvit``.
"""

from __future__ import annotations

import importlib
import math
import pkgutil
from typing import Any, Callable

from torch import nn

from bm2cp.config import config_to_dict
from bm2cp.errors import ConfigError
from bm2cp.models.backbones.identity import IdentityBackbone
from bm2cp.models.backbones.resnet_bev import ResNetBEVBackbone
from bm2cp.models.config import DetectorConfig, detector_config
from bm2cp.models.collaboration import Collaboration, EarlyFusion, FeatureFusion, LateFusion, NoCollaboration
from bm2cp.models.detector import CollaborativeDetector
from bm2cp.models.distill import DistillationLoss
from bm2cp.models.heads.anchor_head import AnchorHead
from bm2cp.models.lidar.pillars import PillarEncoder
from bm2cp.models.multiscale import MultiScaleFeatureFusion, collab_fusion, feature_collaboration
from bm2cp.models.parts import BEVGridSpec
from bm2cp.models.registry import COMMUNICATIONS, collab_fusion_part

Builder = Callable[[dict[str, Any]], nn.Module]
Resolver = Callable[[dict[str, Any]], dict[str, Any]]
_BUILDERS: dict[str, Builder] = {}
_RESOLVERS: dict[str, Resolver] = {}
_PROVIDERS: dict[str, str] = {}  # name -> the module that registered its builder


def detector_params(params: dict[str, Any]) -> dict[str, Any]:
    """Every setting of a PointPillars-family detector with ``params`` applied (its :class:`DetectorConfig`)."""
    return config_to_dict(detector_config(params))


def register(name: str, *, resolve: Resolver = detector_params) -> Callable[[Builder], Builder]:
    """Decorator adding a builder under ``name`` (a second builder of the same name is an error, the same
    function of a module imported anew is not); ``resolve`` maps its ``params`` to the complete settings it
    builds from (:func:`resolved_params`)."""

    def deco(fn: Builder) -> Builder:
        old = _BUILDERS.get(name)
        same = old is fn or (old is not None and (old.__module__, old.__qualname__) == (fn.__module__, fn.__qualname__))
        if old is not None and not same:
            raise ValueError(f"model {name!r} is registered twice")
        _BUILDERS[name] = fn
        _RESOLVERS[name] = resolve
        _PROVIDERS[name] = str(getattr(fn, "__module__", "?"))
        return fn

    return deco


def resolved_params(name: str, params: dict[str, Any] | None = None) -> dict[str, Any]:
    """Every setting of model ``name`` with ``params`` applied, as plain data. Building from it gives the same
    model as building from ``params`` today, and keeps giving it when a preset YAML changes later: a run stores
    these, not the few keys it was given."""
    _require(name)
    return _RESOLVERS[name](dict(params or {}))


def is_registered(name: str) -> bool:
    """Whether a builder is registered under ``name``: bm2cp's own, or one of another package that was
    imported (``imports:``, ``--import``) or that a ``bm2cp.methods`` entry point names (:mod:`bm2cp.plugins`,
    loaded here when ``name`` is not found otherwise)."""
    if name not in _BUILDERS:
        _import_builder_modules()
    if name not in _BUILDERS:
        from bm2cp.plugins import load_entry_points

        load_entry_points()
    return name in _BUILDERS


def provider(name: str) -> str | None:
    """The module that registered the builder ``name`` (None when none did; nothing is imported)."""
    return _PROVIDERS.get(name)


def _require(name: str) -> None:
    if not is_registered(name):
        raise ConfigError(f"model.name: unknown model {name!r}; known: {sorted(_BUILDERS)} (a method of another "
                          "package is registered by importing its module: imports: in the experiment, --import, "
                          "or a bm2cp.methods entry point)")


def _import_builder_modules() -> None:
    import bm2cp.models as pkg

    for info in pkgutil.iter_modules(pkg.__path__):
        if info.name.startswith("bm2cp_"):
            importlib.import_module(f"bm2cp.models.{info.name}")


def available_models() -> list[str]:
    """Names of every registered method, those of the ``bm2cp.methods`` entry points included."""
    from bm2cp.plugins import load_entry_points

    _import_builder_modules()
    load_entry_points()
    return sorted(_BUILDERS)


def build_model(name: str, params: dict[str, Any] | None = None) -> nn.Module:
    """The model ``name`` built from ``params``; unknown names or bad parameters raise ConfigError."""
    _require(name)
    return _BUILDERS[name](dict(params or {}))


# ---------------------------------------------------------------------------------------- shared part sets
def pillar_encoder(cfg: DetectorConfig) -> PillarEncoder:
    p = cfg.pillars
    return PillarEncoder(
        grid=cfg.grid.spec(), out_channels=p.channels, max_points=p.max_points,
        max_pillars_train=p.max_pillars_train, max_pillars_test=p.max_pillars_test, sample_train=p.sample_train,
        bn_momentum=cfg.bn_momentum,
    )


def bev_backbone(cfg: DetectorConfig, *, in_channels: int) -> ResNetBEVBackbone:
    b = cfg.backbone
    try:
        return ResNetBEVBackbone(
            in_channels=in_channels, layers=b.layers, strides=b.strides, filters=b.filters,
            upsample_strides=b.upsample_strides, upsample_filters=b.upsample_filters,
            shrink_channels=b.shrink_channels, shrink_kernel=b.shrink_kernel, bn_momentum=cfg.bn_momentum,
            upsample=b.upsample,
        )
    except ValueError as exc:
        raise ConfigError(f"backbone: {exc}") from None


def anchor_head(cfg: DetectorConfig, *, in_channels: int, grid: BEVGridSpec) -> AnchorHead:
    h = cfg.head
    return AnchorHead(
        in_channels=in_channels, grid=grid, anchor_size=h.anchor_size, anchor_z=h.anchor_z,
        anchor_yaws=[math.radians(a) for a in h.anchor_yaws_deg], pos_iou=h.pos_iou, neg_iou=h.neg_iou,
        use_direction=h.use_direction, dir_offset=h.dir_offset, focal_alpha=h.focal_alpha,
        focal_gamma=h.focal_gamma, smooth_l1_beta=h.smooth_l1_beta, cls_weight=h.cls_weight,
        reg_weight=h.reg_weight, dir_weight=h.dir_weight, score_threshold=h.score_threshold, nms_iou=h.nms_iou,
        max_detections=h.max_detections, pre_nms_max=h.pre_nms_max,
    )


Collaborate = Callable[[DetectorConfig, int], Collaboration]


def feature_fusion(
    communication: str | Callable[[DetectorConfig], str],
    fusion: str,
    *,
    confidence_from_config: bool = False,
) -> Collaborate:
    """Intermediate fusion of registered parts (:mod:`bm2cp.models.registry`): the collaborators send with the
    communication ``communication`` (its name, or a function of the config giving it), the ego fuses with the
    collaborative fusion ``fusion``; with ``fusion.multiscale`` one fusion per backbone stage, for a fusion
    registered with a multi-scale form (:mod:`bm2cp.models.multiscale`). ``confidence_from_config``: the
    communication's confidence maps are scored as ``comm.confidence_input`` says; else on the raw maps."""
    def build(cfg: DetectorConfig, channels: int) -> FeatureFusion | MultiScaleFeatureFusion:
        sent_with = communication(cfg) if callable(communication) else communication
        part = collab_fusion_part(fusion, cfg, key="fusion", communication=sent_with)
        try:
            fuse = collab_fusion(cfg, lambda c: part.build(cfg, channels=c), channels=channels)
        except ValueError as exc:
            raise ConfigError(f"fusion: {exc}") from None
        confidence = cfg.comm.confidence_input if confidence_from_config else "features"  # checked by its type
        comm = COMMUNICATIONS.get(sent_with, key="communication").build(cfg, channels=channels)
        return feature_collaboration(cfg, communication=comm, fusion=fuse, confidence_input=confidence)

    return build


def pointpillars(
    params: dict[str, Any],
    *,
    collaborate: Collaborate,
    fuse_before_backbone: Callable[[DetectorConfig], bool] | None = None,
) -> CollaborativeDetector:
    """A PointPillars detector collaborating as ``collaborate(cfg, channels of the sent maps)`` builds
    (``fuse_before_backbone``: True fuses the pillar maps and runs the backbone on the fused ego map)."""
    cfg = detector_config(params)
    encoder = pillar_encoder(cfg)
    network = bev_backbone(cfg, in_channels=encoder.out_channels)
    head_grid = encoder.grid.downsample(network.stride)
    if fuse_before_backbone is not None and fuse_before_backbone(cfg):
        if cfg.fusion.multiscale:
            raise ConfigError("fusion.multiscale: this method fuses before the backbone (fcooper / max: set "
                              "fusion.fcooper_stage: backbone)")
        backbone, ego_backbone = IdentityBackbone(channels=encoder.out_channels), network
    else:
        backbone, ego_backbone = network, None
    head = anchor_head(cfg, in_channels=network.out_channels, grid=head_grid)
    collaboration = collaborate(cfg, backbone.out_channels)
    if cfg.fusion.multiscale and not isinstance(collaboration, MultiScaleFeatureFusion):
        raise ConfigError(f"fusion.multiscale: {type(collaboration).__name__} fuses no intermediate features "
                          "(multi-scale fusion is for attention, where2comm, concat, max and bm2cp)")
    return CollaborativeDetector(
        lidar_encoder=encoder, backbone=backbone, head=head, collaboration=collaboration, ego_backbone=ego_backbone,
    )


# ------------------------------------------------------------------------------------------------ methods
@register("no_fusion")
def no_fusion(params: dict[str, Any]) -> CollaborativeDetector:
    """Ego only: no communication."""
    return pointpillars(params, collaborate=lambda cfg, c: NoCollaboration())


@register("late")
def late(params: dict[str, Any]) -> CollaborativeDetector:
    """Late fusion: boxes sent and merged with rotated NMS in the ego frame."""
    return pointpillars(params, collaborate=lambda cfg, c: LateFusion())


@register("early")
def early(params: dict[str, Any]) -> CollaborativeDetector:
    """Early fusion: raw points sent, merged in the ego frame and voxelised once."""
    return pointpillars(params, collaborate=lambda cfg, c: EarlyFusion())


@register("fcooper")
@register("max")
def fcooper(params: dict[str, Any]) -> CollaborativeDetector:
    """F-Cooper: element-wise max fusion where ``fusion.fcooper_stage`` says (``FusionConfig``): over the
    non-empty pillars the collaborators send, before the backbone (the original's VFF, default), or over
    dense backbone outputs (OpenCOOD's re-implementation)."""
    def before(cfg: DetectorConfig) -> bool:
        return cfg.fusion.fcooper_stage == "pillars"

    def communication(cfg: DetectorConfig) -> str:
        return "occupied" if before(cfg) else "dense"

    return pointpillars(params, collaborate=feature_fusion(communication, "max"), fuse_before_backbone=before)


@register("concat")
def concat(params: dict[str, Any]) -> CollaborativeDetector:
    """Dense BEV features, [ego, max of collaborators] concatenated and mixed by a 1x1 conv."""
    return pointpillars(params, collaborate=feature_fusion("dense", "concat"))


@register("attention")
def attention(params: dict[str, Any]) -> CollaborativeDetector:
    """Dense BEV features, per-cell multi-head attention across agents (OpenCOOD AttFusion, learned)."""
    return pointpillars(params, collaborate=feature_fusion("dense", "attention"))


@register("where2comm")
def where2comm(params: dict[str, Any]) -> CollaborativeDetector:
    """Where2comm: confidence-selected sparse BEV cells, attention fusion."""
    return pointpillars(params, collaborate=feature_fusion("where2comm", "attention", confidence_from_config=True))


@register("v2vnet")
def v2vnet(params: dict[str, Any]) -> CollaborativeDetector:
    """V2VNet: dense BEV features, K rounds of masked mean messages and ConvGRU updates (``fusion.v2vnet``)."""
    return pointpillars(params, collaborate=feature_fusion("dense", "v2vnet"))


@register("cobevt")
def cobevt(params: dict[str, Any]) -> CollaborativeDetector:
    """CoBEVT: dense BEV features, fused axial (local window + dilated grid) attention over agents x cells."""
    return pointpillars(params, collaborate=feature_fusion("dense", "cobevt"))


@register("when2com")
def when2com(params: dict[str, Any]) -> CollaborativeDetector:
    """When2com: request / match / select handshake with learned keys and queries, pruned links at test,
    the ego's map the attention-weighted sum of the agents' maps (``fusion.when2com``)."""
    return pointpillars(params, collaborate=feature_fusion("when2com", "when2com"))


@register("v2xvit")
def v2xvit(params: dict[str, Any]) -> CollaborativeDetector:
    """V2X-ViT: dense BEV features, delay-aware positional encoding, heterogeneous multi-agent attention and
    multi-scale window attention (``fusion.v2xvit``)."""
    return pointpillars(params, collaborate=feature_fusion("dense", "v2xvit"))


@register("disconet")
def disconet(params: dict[str, Any]) -> CollaborativeDetector:
    """DiscoNet: dense BEV features, per-cell edge weights softmaxed over agents (``fusion.disconet``), trained
    against a frozen early-fusion teacher (``distill``: its run folder or packaged weights, loaded for training
    only)."""
    model = pointpillars(params, collaborate=feature_fusion("dense", "disconet"))
    distill = detector_config(params).distill
    if distill.weight > 0:  # the detector adds the loss's terms to the task loss (CollaborativeDetector.loss)
        model.aux_loss = DistillationLoss(teacher=distill.teacher, weight=distill.weight, grid=model.head.grid,
                                          channels=model.fusion.out_channels)
    return model
