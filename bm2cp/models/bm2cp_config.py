"""Typed settings of the BM2CP model (the zoo's ``params`` mapping), with the ablation switches of Table 3.

The shared detector sections (grid, pillars, backbone, head, fusion) are those of :mod:`bm2cp.models.config`
(preset ``pointpillars_<scale>.yaml``); ``bm2cp_<scale>.yaml`` overlays them and adds the BM2CP sections;
``params`` overlay both. ``scale``: ``lite`` (CPU) or ``full`` (the paper's settings: the field's PointPillars
and its Lift-Splat-Shoot camera branch, ``bm2cp_full.yaml``). Ablations: ``modal.strategy`` biased / equal /
none (Table 3a), ``camera.depth_mode`` none / ego / all (Table 3b), ``collab.strategy`` attention / max /
concat (Table 3c).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any, Literal

from bm2cp.config import config_from_dict, ranged, read_yaml_mapping
from bm2cp.errors import ConfigError
from bm2cp.models.config import CONFIG_DIR, MAX_RANGE_M, MAX_WEIGHT, MAX_WIDTH, SCALES, DetectorConfig, merge_params
from bm2cp.models.collaboration import ConfidenceInput
from bm2cp.models.comm.preference import ImportanceGradient, TrainSelection


@dataclass(kw_only=True)
class CameraSettings:
    """Camera branch (Lift-Splat) and cooperative depth; its BEV channels are the pillars' channels.

    ``enabled: false`` builds BM2CP without a camera encoder (every agent LiDAR-only, for comparisons).
    ``z_range``: z extent of the camera BEV cell in the LiDAR frame; ``None`` (default) takes the detection grid's
    (``grid.pc_range``), so the frustum is cut to the detected volume. ``depth_loss_weight``: weight of the depth
    cross entropy; 0 trains depth only through detection, as the paper (Sec. 3.2, no depth loss); the presets
    set it (:mod:`bm2cp.models.camera.depth_loss` says why).
    """

    enabled: bool = True
    num_bins: int = ranged(48, ge=2, le=512)
    d_min: float = ranged(2.0, gt=0.0, le=MAX_RANGE_M)
    d_max: float = ranged(50.0, gt=0.0, le=MAX_RANGE_M)
    bin_mode: Literal["LID", "UD"] = "LID"
    widths: tuple[int, ...] = ranged((32, 64, 96), ge=1, le=MAX_WIDTH)
    blocks_per_stage: int = ranged(1, ge=1, le=16)
    head_channels: int = ranged(64, ge=1, le=MAX_WIDTH)
    z_range: tuple[float, float] | None = ranged(None, ge=-MAX_RANGE_M, le=MAX_RANGE_M)
    depth_mode: Literal["none", "ego", "all"] = "all"
    share_depth_with: Literal["all", "ego"] = "all"
    depth_loss_weight: float = ranged(0.0, ge=0.0, le=MAX_WEIGHT)

    def __post_init__(self) -> None:
        if not self.d_min < self.d_max:
            raise ConfigError(f"camera: need 0 < d_min < d_max, got {self.d_min}, {self.d_max}")
        if self.z_range is not None and not self.z_range[0] < self.z_range[1]:
            raise ConfigError(f"camera.z_range: need z_min < z_max, got {list(self.z_range)}")


@dataclass(kw_only=True)
class ModalSettings:
    """Modal fusion strategy (Table 3a) and the camera-voxel filter (:mod:`bm2cp.models.fusion.modal_filter`).

    ``token_grid``: (ty, tx) LiDAR tokens the camera-only voxels attend to. ``filter_threshold``: the paper's 0.5 on
    the filter weight, applied at evaluation; training multiplies by the weight (soft). ``filter_loss_weight``:
    weight of the filter's class-balanced BCE on the GT footprint (:mod:`bm2cp.models.fusion.filter_loss`, our
    addition: the paper trains the filter through the detection loss alone, which is ``0`` here); biased only.
    ``strategy`` names a modal fusion of :data:`bm2cp.models.registry.MODAL_FUSIONS` (built in: biased, equal,
    none).
    """

    strategy: str = "biased"
    num_heads: int = ranged(4, ge=1, le=64)
    token_grid: tuple[int, int] = ranged((8, 16), ge=1, le=256)
    filter_threshold: float = ranged(0.5, gt=0.0, lt=1.0)
    filter_loss_weight: float = ranged(0.0, ge=0.0, le=MAX_WEIGHT)

    def __post_init__(self) -> None:
        from bm2cp.models.registry import MODAL_FUSIONS  # its factories build from this module's config

        MODAL_FUSIONS.get(self.strategy, key="modal.strategy")


@dataclass(kw_only=True)
class PreferenceSettings:
    """Preference-map thresholds (paper: 0 for hybrid cells, 0.5 otherwise and for agents without hybrid cells).

    ``importance``: what ``f_cls`` is. ``learned`` (default): BM2CP's own calibrated importance head, trained with
    ``importance_loss_weight`` times a BCE on each agent's GT footprint (:mod:`bm2cp.models.comm.importance`).
    ``detection_head``: the shared detection head's scores (the release's choice), on the maps that
    ``confidence_input`` names: ``fused_alone`` (each agent's map through the collaborative fusion on its own,
    what the head is trained on) or ``features`` (the raw map). ``train_selection``: what a collaborator sends in
    training, ``mask`` (the preference mask, as at evaluation) or ``random_topk`` (Where2comm's random top-K of
    the importance; :mod:`bm2cp.models.comm.preference`). ``importance_gradient``: what the importance loss
    trains, ``backbone`` (the head and the map it reads) or ``head`` (the head alone, on the detached map).
    """

    importance: Literal["learned", "detection_head"] = "learned"
    train_selection: TrainSelection = "mask"
    importance_gradient: ImportanceGradient = "backbone"
    importance_loss_weight: float = ranged(1.0, ge=0.0, le=MAX_WEIGHT)
    confidence_input: ConfidenceInput = "fused_alone"
    hybrid_threshold: float = ranged(0.0, ge=0.0, le=1.0)
    lidar_threshold: float = ranged(0.5, ge=0.0, le=1.0)
    camera_threshold: float = ranged(0.5, ge=0.0, le=1.0)
    normal_threshold: float = ranged(0.5, ge=0.0, le=1.0)
    no_hybrid_threshold: float = ranged(0.5, ge=0.0, le=1.0)


@dataclass(kw_only=True)
class CollabSettings:
    """Collaborative fusion in the ego frame: ``strategy`` names a fusion of
    :data:`bm2cp.models.registry.COLLAB_FUSIONS` (Table 3c's attention, max and concat; also v2vnet, cobevt,
    v2xvit, disconet, or another package's; attention heads: ``fusion.attention_heads``)."""

    strategy: str = "attention"

    def __post_init__(self) -> None:
        from bm2cp.models.registry import COLLAB_FUSIONS  # its factories build from this module's config

        COLLAB_FUSIONS.get(self.strategy, key="collab.strategy")


#: Top-level keys of the BM2CP sections; every other key belongs to :class:`DetectorConfig`.
BM2CP_SECTIONS = ("camera", "modal", "preference", "collab")


@dataclass(kw_only=True)
class BM2CPSections:
    """The BM2CP-specific sections."""

    camera: CameraSettings = field(default_factory=CameraSettings)
    modal: ModalSettings = field(default_factory=ModalSettings)
    preference: PreferenceSettings = field(default_factory=PreferenceSettings)
    collab: CollabSettings = field(default_factory=CollabSettings)


@dataclass(kw_only=True)
class BM2CPConfig:
    """All BM2CP settings: the shared detector's (grid, pillars, backbone, head, fusion, ...) and BM2CP's."""

    detector: DetectorConfig = field(default_factory=DetectorConfig)
    bm2cp: BM2CPSections = field(default_factory=BM2CPSections)


def bm2cp_config(params: dict[str, Any] | None = None) -> BM2CPConfig:
    """``pointpillars_<scale>.yaml`` (less its Where2comm ``comm`` section) < ``bm2cp_<scale>.yaml`` < ``params``.

    ``params`` is one flat mapping (as for the PointPillars baselines): the keys of :data:`BM2CP_SECTIONS` go to
    the BM2CP sections, the others to :class:`DetectorConfig`; unknown keys raise :class:`ConfigError`.
    """
    params = dict(params or {})
    known = sorted({f.name for f in dataclasses.fields(DetectorConfig)} - {"comm"} | set(BM2CP_SECTIONS))
    unknown = sorted(set(params) - set(known))
    if unknown:
        raise ConfigError(f"model.params: unknown key(s) {unknown} for bm2cp; known keys: {known}")
    scale = params.get("scale", "lite")
    if scale not in SCALES:
        raise ConfigError(f"model.params.scale: {scale!r} is not one of {list(SCALES)}")
    base = read_yaml_mapping(CONFIG_DIR / f"pointpillars_{scale}.yaml")
    base.pop("comm", None)
    path = CONFIG_DIR / f"bm2cp_{scale}.yaml"
    data = merge_params(merge_params(base, read_yaml_mapping(path)), params)
    source = f"{path} + model.params"
    ours = {k: data.pop(k) for k in BM2CP_SECTIONS if k in data}
    return BM2CPConfig(
        detector=config_from_dict(DetectorConfig, data, source=source),
        bm2cp=config_from_dict(BM2CPSections, ours, source=source),
    )
