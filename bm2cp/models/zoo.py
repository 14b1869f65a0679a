"""Named model builders: every method is a composition of shared parts.

``@register("name")`` marks a builder ``fn(params: dict) -> nn.Module``; ``build_model(name, params)`` calls it.
Builders of this module are the LiDAR baselines on PointPillars (``params``: ``scale`` = ``lite`` | ``full``
plus overrides of :class:`~bm2cp.models.config.DetectorConfig`). Builders in other modules of
``bm2cp.models`` named ``bm2cp_*`` (BM2CP and its variants) register themselves the same way and are
imported on the first lookup.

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
from bm2cp.models.comm.dense import DenseCommunication
from bm2cp.models.comm.occupied import OccupiedCommunication
from bm2cp.models.comm.when2com import When2comCommunication
from bm2cp.models.comm.where2comm import Where2commCommunication
from bm2cp.models.config import DetectorConfig, detector_config
from bm2cp.models.collaboration import Collaboration, EarlyFusion, FeatureFusion, LateFusion, NoCollaboration
from bm2cp.models.detector import CollaborativeDetector
from bm2cp.models.fusion.attention import AttentionFusion
from bm2cp.models.fusion.cobevt import CoBEVTFusion
from bm2cp.models.distill import DistillationLoss
from bm2cp.models.fusion.collab import ConcatFusion, MaxFusion
from bm2cp.models.fusion.disconet import DiscoFusion
from bm2cp.models.fusion.v2vnet import V2VNetFusion
from bm2cp.models.fusion.v2xvit import V2XViTFusion
from bm2cp.models.fusion.when2com import When2comFusion
from bm2cp.models.heads.anchor_head import AnchorHead
from bm2cp.models.lidar.pillars import PillarEncoder
from bm2cp.models.multiscale import MultiScaleFeatureFusion, collab_fusion, feature_collaboration
from bm2cp.models.parts import BEVGridSpec, CollabFusion, Communication

Builder = Callable[[dict[str, Any]], nn.Module]
Resolver = Callable[[dict[str, Any]], dict[str, Any]]
_BUILDERS: dict[str, Builder] = {}
_RESOLVERS: dict[str, Resolver] = {}


def detector_params(params: dict[str, Any]) -> dict[str, Any]:
    """Every setting of a PointPillars-family detector with ``params`` applied (its :class:`DetectorConfig`)."""
    return config_to_dict(detector_config(params))


def register(name: str, *, resolve: Resolver = detector_params) -> Callable[[Builder], Builder]:
    """Decorator adding a builder under ``name`` (a second builder of the same name is an error); ``resolve``
    maps its ``params`` to the complete settings it builds from (:func:`resolved_params`)."""

    def deco(fn: Builder) -> Builder:
        if name in _BUILDERS and _BUILDERS[name] is not fn:
            raise ValueError(f"model {name!r} is registered twice")
        _BUILDERS[name] = fn
        _RESOLVERS[name] = resolve
        return fn

    return deco


def resolved_params(name: str, params: dict[str, Any] | None = None) -> dict[str, Any]:
    """Every setting of model ``name`` with ``params`` applied, as plain data. Building from it gives the same
    model as building from ``params`` today, and keeps giving it when a preset YAML changes later: a run stores
    these, not the few keys it was given."""
    _require(name)
    return _RESOLVERS[name](dict(params or {}))


def is_registered(name: str) -> bool:
    if name not in _BUILDERS:
        _import_builder_modules()
    return name in _BUILDERS


def _require(name: str) -> None:
    if not is_registered(name):
        raise ConfigError(f"model.name: unknown model {name!r}; known: {sorted(_BUILDERS)}")


def _import_builder_modules() -> None:
    import bm2cp.models as pkg

    for info in pkgutil.iter_modules(pkg.__path__):
        if info.name.startswith("bm2cp_"):
            importlib.import_module(f"bm2cp.models.{info.name}")


def available_models() -> list[str]:
    """Names of every registered method."""
    _import_builder_modules()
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


def _dense(cfg: DetectorConfig) -> DenseCommunication:
    return DenseCommunication()


def _attention(cfg: DetectorConfig, channels: int) -> AttentionFusion:
    return AttentionFusion(channels=channels, heads=cfg.fusion.attention_heads,
                           temperature=cfg.fusion.attention_temperature)


def where2comm_communication(cfg: DetectorConfig) -> Where2commCommunication:
    c = cfg.comm
    return Where2commCommunication(
        threshold=c.threshold, smooth_kernel=c.smooth_kernel, smooth_sigma=c.smooth_sigma,
        random_topk_train=c.random_topk_train,
    )


Collaborate = Callable[[DetectorConfig, int], Collaboration]


def feature_fusion(
    communication: Callable[[DetectorConfig], Communication],
    fusion: Callable[[DetectorConfig, int], CollabFusion],
    *,
    confidence_from_config: bool = False,
    multiscale: bool = False,
) -> Collaborate:
    """Intermediate fusion with these parts (``confidence_from_config``: the communication's confidence maps
    are scored as ``comm.confidence_input`` says; else on the raw maps). ``multiscale``: the fusion is per cell
    and has a multi-scale form, one ``fusion(cfg, C_l)`` per backbone stage, built when ``fusion.multiscale``
    is set (:mod:`bm2cp.models.multiscale`)."""
    def build(cfg: DetectorConfig, channels: int) -> FeatureFusion | MultiScaleFeatureFusion:
        if cfg.fusion.multiscale and not multiscale:
            raise ConfigError("fusion.multiscale: this method's fusion has no multi-scale form (multi-scale fusion "
                              "is for the per-cell fusions: attention, where2comm, concat, max, bm2cp)")
        try:
            fuse = collab_fusion(cfg, lambda c: fusion(cfg, c), channels=channels)
        except ValueError as exc:
            raise ConfigError(f"fusion: {exc}") from None
        confidence = cfg.comm.confidence_input if confidence_from_config else "features"  # checked by its type
        return feature_collaboration(cfg, communication=communication(cfg), fusion=fuse, confidence_input=confidence)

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

    def communication(cfg: DetectorConfig) -> Communication:
        return OccupiedCommunication() if before(cfg) else DenseCommunication()

    return pointpillars(params, collaborate=feature_fusion(communication, lambda cfg, c: MaxFusion(channels=c),
                                                           multiscale=True), fuse_before_backbone=before)


@register("concat")
def concat(params: dict[str, Any]) -> CollaborativeDetector:
    """Dense BEV features, [ego, max of collaborators] concatenated and mixed by a 1x1 conv."""
    return pointpillars(params, collaborate=feature_fusion(
        _dense, lambda cfg, c: ConcatFusion(channels=c, bn_momentum=cfg.bn_momentum), multiscale=True))


@register("attention")
def attention(params: dict[str, Any]) -> CollaborativeDetector:
    """Dense BEV features, per-cell multi-head attention across agents (OpenCOOD AttFusion, learned)."""
    return pointpillars(params, collaborate=feature_fusion(_dense, _attention, multiscale=True))


@register("where2comm")
def where2comm(params: dict[str, Any]) -> CollaborativeDetector:
    """Where2comm: confidence-selected sparse BEV cells, attention fusion."""
    return pointpillars(params, collaborate=feature_fusion(where2comm_communication, _attention,
                                                           confidence_from_config=True, multiscale=True))


@register("v2vnet")
def v2vnet(params: dict[str, Any]) -> CollaborativeDetector:
    """V2VNet: dense BEV features, K rounds of masked mean messages and ConvGRU updates (``fusion.v2vnet``)."""
    return pointpillars(params, collaborate=feature_fusion(
        _dense, lambda cfg, c: V2VNetFusion(channels=c, rounds=cfg.fusion.v2vnet.rounds,
                                            kernel=cfg.fusion.v2vnet.kernel)))


@register("cobevt")
def cobevt(params: dict[str, Any]) -> CollaborativeDetector:
    """CoBEVT: dense BEV features, fused axial (local window + dilated grid) attention over agents x cells."""
    def fusion(cfg: DetectorConfig, c: int) -> CoBEVTFusion:
        f = cfg.fusion.cobevt
        return CoBEVTFusion(channels=c, depth=f.depth, window=f.window, dim_head=f.dim_head,
                            ffn_ratio=f.ffn_ratio, dropout=f.dropout, max_agents=f.max_agents)

    return pointpillars(params, collaborate=feature_fusion(_dense, fusion))


@register("when2com")
def when2com(params: dict[str, Any]) -> CollaborativeDetector:
    """When2com: request / match / select handshake with learned keys and queries, pruned links at test,
    the ego's map the attention-weighted sum of the agents' maps (``fusion.when2com``)."""
    def communication(cfg: DetectorConfig) -> When2comCommunication:
        # The key / query MLPs flatten the backbone's output map: its channels and grid fix their sizes.
        network = bev_backbone(cfg, in_channels=cfg.pillars.channels)
        w = cfg.fusion.when2com
        return When2comCommunication(
            channels=network.out_channels, map_shape=cfg.grid.spec().downsample(network.stride).shape,
            query_size=w.query_size, key_size=w.key_size, mlp_hidden=w.mlp_hidden,
            encoder_channels=w.encoder_channels, encoder_strides=w.encoder_strides,
            prune_threshold=w.prune_threshold, bn_momentum=cfg.bn_momentum,
        )

    return pointpillars(params, collaborate=feature_fusion(communication, lambda cfg, c: When2comFusion(channels=c)))


@register("v2xvit")
def v2xvit(params: dict[str, Any]) -> CollaborativeDetector:
    """V2X-ViT: dense BEV features, delay-aware positional encoding, heterogeneous multi-agent attention and
    multi-scale window attention (``fusion.v2xvit``)."""
    def fusion(cfg: DetectorConfig, c: int) -> V2XViTFusion:
        f = cfg.fusion.v2xvit
        return V2XViTFusion(channels=c, depth=f.depth, heads=f.heads, dim_head=f.dim_head, windows=f.windows,
                            window_heads=f.window_heads, window_dim_heads=f.window_dim_heads,
                            ffn_ratio=f.ffn_ratio, dropout=f.dropout, dpe_ratio=f.dpe_ratio)

    return pointpillars(params, collaborate=feature_fusion(_dense, fusion))


@register("disconet")
def disconet(params: dict[str, Any]) -> CollaborativeDetector:
    """DiscoNet: dense BEV features, per-cell edge weights softmaxed over agents (``fusion.disconet``), trained
    against a frozen early-fusion teacher (``distill``: its run folder, loaded for training only)."""
    model = pointpillars(params, collaborate=feature_fusion(
        _dense, lambda cfg, c: DiscoFusion(channels=c, hidden=cfg.fusion.disconet.hidden, bn_momentum=cfg.bn_momentum)))
    distill = detector_config(params).distill
    if distill.weight > 0:  # the detector adds the loss's terms to the task loss (CollaborativeDetector.loss)
        model.aux_loss = DistillationLoss(teacher=distill.teacher, weight=distill.weight, grid=model.head.grid,
                                          channels=model.fusion.out_channels)
    return model
