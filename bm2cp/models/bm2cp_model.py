"""The BM2CP model in the zoo (``bm2cp``) and its Table 3 ablation variants, composed from shared parts.

Composition (a :class:`CollaborativeDetector` with a :class:`FeatureFusion` collaboration)::

    PointPillars (own frame) ─┐
    LiftSplatEncoder ─────────┴─ BiasedModalFusion ─ ResNet BEV backbone ─ PreferenceCommunication
      (images + cooperative depth;       (biased / equal / none)              (preference map + confidence
       depth messages between agents)                                          mask, sparse BEV messages)
      ─ receive + warp into the ego frame ─ AttentionFusion / MaxFusion / ConcatFusion ─ AnchorHead

The importance map of the preference mask is BM2CP's own calibrated importance head on every agent's BEV
(``preference.importance``, see :class:`PreferenceSettings`). The loss is the head's detection loss on the
fused ego map, plus the importance head's BCE (:class:`ImportanceLoss`) and, when their weights are set, the
depth classification loss (:class:`DepthLoss`) and the camera filter's BCE (:class:`CameraFilterLoss`). Every agent, ego or not, may lack its camera or its LiDAR: the parts
take identity paths for what exists, so the same weights run every sensor combination without fine-tuning.

``params`` (see :mod:`bm2cp.models.bm2cp_config`): ``scale`` (lite | full) plus overrides, e.g.
``{"modal": {"strategy": "equal"}, "camera": {"depth_mode": "ego"}, "collab": {"strategy": "max"}}``; the
modal and collaborative fusions are named parts of :mod:`bm2cp.models.registry` (``collab.strategy: v2vnet``
runs BM2CP with V2VNet's fusion; another package's registered fusion plugs in the same way). Named
shortcuts for the ablations are registered too: ``bm2cp_modal_equal``, ``bm2cp_modal_none``,
``bm2cp_depth_none``, ``bm2cp_depth_ego``, ``bm2cp_collab_max``, ``bm2cp_collab_concat``, ``bm2cp_lidar_only``.
"""

from __future__ import annotations

from typing import Any, Callable

from bm2cp.config import config_to_dict
from bm2cp.errors import ConfigError
from bm2cp.models.bm2cp_config import BM2CPConfig, bm2cp_config
from bm2cp.models.config import merge_params
from bm2cp.models.camera.depth_loss import DepthLoss
from bm2cp.models.camera.lss import LiftSplatEncoder
from bm2cp.models.aux_losses import combine
from bm2cp.models.depth.cooperative import DepthSources, NearbyDepth, OwnDepth, PredictedDepth
from bm2cp.models.comm.importance import ImportanceHead, ImportanceLoss
from bm2cp.models.comm.preference import PreferenceCommunication
from bm2cp.models.detector import CollaborativeDetector
from bm2cp.models.fusion.filter_loss import CameraFilterLoss
from bm2cp.models.multiscale import collab_fusion, feature_collaboration
from bm2cp.models.parts import AuxiliaryLoss
from bm2cp.models.registry import COLLAB_FUSIONS, MODAL_FUSIONS, collab_fusion_part  # noqa: F401 - re-exported
from bm2cp.models.zoo import anchor_head, bev_backbone, pillar_encoder, register


# Table 3b's rows, by the config names of their classes: the only place a name becomes a depth source. The
# modal fusions (Table 3a) and the collaborative fusions (Table 3c) are the named parts of
# bm2cp.models.registry, so that another package's fusion plugs in by name.
DEPTH_SOURCES: dict[str, Callable[[BM2CPConfig], DepthSources]] = {
    "none": lambda cfg: PredictedDepth(),
    "ego": lambda cfg: OwnDepth(),
    "all": lambda cfg: NearbyDepth(ego_only=cfg.bm2cp.camera.share_depth_with == "ego"),
}


def build_bm2cp_from_config(cfg: BM2CPConfig) -> CollaborativeDetector:
    """The BM2CP detector of a resolved config."""
    shared, ours = cfg.detector, cfg.bm2cp
    lidar = pillar_encoder(shared)
    channels = lidar.out_channels
    cam_cfg = ours.camera
    camera = None
    try:
        if cam_cfg.enabled:
            camera = LiftSplatEncoder(
                grid=lidar.grid, out_channels=channels, num_bins=cam_cfg.num_bins, d_min=cam_cfg.d_min,
                d_max=cam_cfg.d_max, bin_mode=cam_cfg.bin_mode, widths=tuple(cam_cfg.widths),
                blocks_per_stage=cam_cfg.blocks_per_stage, head_channels=cam_cfg.head_channels,
                z_range=None if cam_cfg.z_range is None else tuple(cam_cfg.z_range),
                depth_sources=DEPTH_SOURCES[cam_cfg.depth_mode](cfg),
            )
        modal = MODAL_FUSIONS.get(ours.modal.strategy, key="modal.strategy").build(cfg, channels=channels)
        backbone = bev_backbone(shared, in_channels=channels)
        head_channels = backbone.out_channels
        # one fusion after the backbone, or one per stage with fusion.multiscale (bm2cp.models.multiscale)
        collab = collab_fusion_part(ours.collab.strategy, shared, key="collab.strategy", communication="preference")
        fusion = collab_fusion(shared, lambda c: collab.build(shared, channels=c), channels=head_channels)
    except ValueError as exc:
        raise ConfigError(f"bm2cp: {exc}") from None
    p = ours.preference
    learned = p.importance == "learned"
    comm = PreferenceCommunication(
        importance=ImportanceHead(channels=head_channels) if learned else None,
        hybrid_threshold=p.hybrid_threshold, lidar_threshold=p.lidar_threshold, camera_threshold=p.camera_threshold,
        normal_threshold=p.normal_threshold, no_hybrid_threshold=p.no_hybrid_threshold,
        train_selection=p.train_selection, importance_gradient=p.importance_gradient,
    )
    head_grid = lidar.grid.downsample(backbone.stride)
    losses: list[AuxiliaryLoss] = []
    if camera is not None and cam_cfg.depth_loss_weight > 0:
        losses.append(DepthLoss(weight=cam_cfg.depth_loss_weight))
    if camera is not None and ours.modal.strategy == "biased" and ours.modal.filter_loss_weight > 0:
        losses.append(CameraFilterLoss(weight=ours.modal.filter_loss_weight))
    if learned and p.importance_loss_weight > 0:
        losses.append(ImportanceLoss(weight=p.importance_loss_weight, grid=head_grid))
    return CollaborativeDetector(
        lidar_encoder=lidar,
        camera_encoder=camera,
        modal_fusion=modal,
        backbone=backbone,
        head=anchor_head(shared, in_channels=head_channels, grid=head_grid),
        collaboration=feature_collaboration(shared, communication=comm, fusion=fusion,
                                            confidence_input=p.confidence_input),
        aux_loss=combine(losses),
    )


def bm2cp_params(params: dict[str, Any]) -> dict[str, Any]:
    """Every BM2CP setting with ``params`` applied, as one flat mapping like ``params`` (detector keys but the
    unused Where2comm ``comm`` section, plus the BM2CP sections)."""
    cfg = bm2cp_config(params)
    detector = config_to_dict(cfg.detector)
    detector.pop("comm")
    return {**detector, **config_to_dict(cfg.bm2cp)}


@register("bm2cp", resolve=bm2cp_params)
def build_bm2cp(params: dict[str, Any]) -> CollaborativeDetector:
    """BM2CP (biased modal fusion, cooperative depth from all agents, attention collaboration)."""
    return build_bm2cp_from_config(bm2cp_config(params))


def _variant(name: str, override: dict[str, Any], doc: str) -> None:
    def builder(params: dict[str, Any]) -> CollaborativeDetector:
        return build_bm2cp_from_config(bm2cp_config(merge_params(dict(params), override)))

    builder.__name__ = builder.__qualname__ = f"build_{name}"
    builder.__doc__ = doc
    register(name, resolve=lambda params: bm2cp_params(merge_params(dict(params), override)))(builder)


_variant("bm2cp_modal_equal", {"modal": {"strategy": "equal"}}, "Table 3a: equal (unguided) modal fusion.")
_variant("bm2cp_modal_none", {"modal": {"strategy": "none"}}, "Table 3a: camera and LiDAR cells simply added.")
_variant("bm2cp_depth_none", {"camera": {"depth_mode": "none"}}, "Table 3b: predicted depth only.")
_variant("bm2cp_depth_ego", {"camera": {"depth_mode": "ego"}}, "Table 3b: own LiDAR depth only.")
_variant("bm2cp_collab_max", {"collab": {"strategy": "max"}}, "Table 3c: max collaborative fusion.")
_variant("bm2cp_collab_concat", {"collab": {"strategy": "concat"}}, "Table 3c: concat collaborative fusion.")
_variant("bm2cp_lidar_only", {"camera": {"enabled": False}}, "BM2CP without a camera encoder.")
