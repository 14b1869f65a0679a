"""Typed settings of the PointPillars-family detectors, read from ``bm2cp/configs/models/pointpillars_<scale>.yaml``.

Two scales: ``full`` (``pointpillars_full.yaml``) is the field's PointPillars setting (Lang et al., CVPR 2019;
OPV2V range at 0.4 m pillars, as in OpenCOOD's configs) with a ResNet [3, 4, 5] backbone and the head at stride
2, i.e. 0.8 m anchors; ``lite`` (``pointpillars_lite.yaml``) is this package's CPU scale (0.8 m pillars,
128 x 64) with a narrower backbone whose output keeps stride 1, so that the head (and the collaborative fusion)
work on the same 0.8 m cells as ``full`` and anchor assignment sees the same number of positives per object.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from bm2cp.config import config_from_dict, merge_mappings, ranged, read_yaml_mapping
from bm2cp.errors import ConfigError
from bm2cp.models.backbones.resnet_bev import Upsample
from bm2cp.models.collaboration import ConfidenceInput
from bm2cp.models.parts import BEVGridSpec

CONFIG_DIR = Path(__file__).resolve().parent.parent / "configs" / "models"
SCALES = ("lite", "full")
#: Bounds shared by the sections below (:func:`bm2cp.config.ranged`). Sizes are bounded generously (tens of
#: times the ``full`` presets) but finitely, since each scales the memory a model takes.
MAX_RANGE_M = 1000.0  # |coordinate| of a grid or anchor setting, metres
MAX_WIDTH = 4096  # channels of any layer
MAX_WEIGHT = 1e4  # a loss term's weight
#: Most cells of the BEV grid (nx * ny): 2**23, over 40 times the full OPV2V grid (704 x 192).
MAX_GRID_CELLS = 1 << 23
#: Most point slots of the pillar tensors (max_pillars x max_points): 2**25, over 10 times the full preset's.
MAX_PILLAR_POINTS = 1 << 25


@dataclass(kw_only=True)
class GridConfig:
    pc_range: list[float] = ranged(default_factory=lambda: [-51.2, -25.6, -3.0, 51.2, 25.6, 1.0],
                                   ge=-MAX_RANGE_M, le=MAX_RANGE_M)
    voxel_size: list[float] = ranged(default_factory=lambda: [0.8, 0.8, 4.0], ge=0.05, le=100.0)

    def __post_init__(self) -> None:
        if len(self.pc_range) == 6 and len(self.voxel_size) == 3:
            cells = 1.0
            for axis in range(2):
                cells *= max(1.0, (self.pc_range[axis + 3] - self.pc_range[axis]) / self.voxel_size[axis])
            if cells > MAX_GRID_CELLS:
                raise ConfigError(f"grid: pc_range {self.pc_range} at voxel_size {self.voxel_size} makes "
                                  f"{cells:.3g} BEV cells, more than {MAX_GRID_CELLS}")

    def spec(self) -> BEVGridSpec:
        try:
            return BEVGridSpec(pc_range=tuple(self.pc_range), voxel_size=tuple(self.voxel_size))
        except ValueError as exc:
            raise ConfigError(f"grid: {exc}") from None


@dataclass(kw_only=True)
class PillarConfig:
    channels: int = ranged(64, ge=1, le=MAX_WIDTH)
    max_points: int = ranged(32, ge=1, le=1024)
    max_pillars_train: int = ranged(32000, ge=1, le=1_000_000)
    max_pillars_test: int = ranged(70000, ge=1, le=1_000_000)
    sample_train: Literal["first", "random"] = "first"

    def __post_init__(self) -> None:
        slots = max(self.max_pillars_train, self.max_pillars_test) * self.max_points
        if slots > MAX_PILLAR_POINTS:
            raise ConfigError(f"pillars: max_pillars_train / max_pillars_test x max_points = {slots} point slots, "
                              f"more than {MAX_PILLAR_POINTS}")


@dataclass(kw_only=True)
class BackboneConfig:
    """``upsample``: ``centred`` transposed convs (default) or OpenCOOD's ``corner`` ones (see ResNetBEVBackbone)."""

    layers: list[int] = ranged(default_factory=lambda: [3, 4, 5], ge=1, le=64)
    strides: list[int] = ranged(default_factory=lambda: [2, 2, 2], ge=1, le=8)
    filters: list[int] = ranged(default_factory=lambda: [64, 128, 256], ge=1, le=MAX_WIDTH)
    upsample_strides: list[int] = ranged(default_factory=lambda: [1, 2, 4], ge=1, le=64)
    upsample_filters: list[int] = ranged(default_factory=lambda: [128, 128, 128], ge=1, le=MAX_WIDTH)
    shrink_channels: int | None = ranged(256, ge=1, le=MAX_WIDTH)
    shrink_kernel: int = ranged(3, ge=1, le=15)
    upsample: Upsample = "centred"


@dataclass(kw_only=True)
class HeadConfig:
    """IoUs, probabilities and the score threshold lie in [0, 1]; ``neg_iou`` may not exceed ``pos_iou`` (an
    anchor cannot be both a positive and a negative)."""

    anchor_size: list[float] = ranged(default_factory=lambda: [3.9, 1.6, 1.56], gt=0.0, le=100.0)
    anchor_z: float = ranged(-1.0, ge=-100.0, le=100.0)
    anchor_yaws_deg: list[float] = ranged(default_factory=lambda: [0.0, 90.0], ge=-360.0, le=360.0)
    pos_iou: float = ranged(0.6, gt=0.0, le=1.0)
    neg_iou: float = ranged(0.45, ge=0.0, le=1.0)
    use_direction: bool = True
    dir_offset: float = ranged(math.pi / 4, ge=-2 * math.pi, le=2 * math.pi)
    focal_alpha: float = ranged(0.25, ge=0.0, le=1.0)
    focal_gamma: float = ranged(2.0, ge=0.0, le=10.0)
    smooth_l1_beta: float = ranged(1.0 / 9.0, ge=0.0, le=10.0)
    cls_weight: float = ranged(1.0, ge=0.0, le=MAX_WEIGHT)
    reg_weight: float = ranged(2.0, ge=0.0, le=MAX_WEIGHT)
    dir_weight: float = ranged(0.2, ge=0.0, le=MAX_WEIGHT)
    score_threshold: float = ranged(0.2, ge=0.0, lt=1.0)
    nms_iou: float = ranged(0.15, ge=0.0, le=1.0)
    max_detections: int = ranged(100, ge=1, le=10_000)
    pre_nms_max: int = ranged(1000, ge=1, le=1_000_000)

    def __post_init__(self) -> None:
        if self.neg_iou > self.pos_iou:
            raise ConfigError(f"head.pos_iou {self.pos_iou} is below head.neg_iou {self.neg_iou}: need "
                              "neg_iou <= pos_iou")
        if not self.anchor_yaws_deg or len(self.anchor_size) != 3:
            raise ConfigError(f"head: anchor_size {self.anchor_size} needs 3 values (l, w, h) and "
                              f"anchor_yaws_deg {self.anchor_yaws_deg} at least one")


@dataclass(kw_only=True)
class CommConfig:
    """Where2comm selection (threshold 0.01 at test, random top-K in training, 5x5 sigma-1 smoothing).

    ``confidence_input``: the maps the detection head scores for the confidence map, ``fused_alone`` (each
    agent's map through the collaborative fusion on its own, what the head is trained on) or ``features``
    (the raw map, Where2comm's own choice). Training selects a random top-K, so either works with the same
    weights. See :class:`~bm2cp.models.collaboration.FeatureFusion`.
    """

    threshold: float = ranged(0.01, ge=0.0, le=1.0)
    smooth_kernel: int = ranged(5, ge=1, le=31)
    smooth_sigma: float = ranged(1.0, gt=0.0, le=100.0)
    random_topk_train: bool = True
    confidence_input: ConfidenceInput = "fused_alone"


@dataclass(kw_only=True)
class V2VNetConfig:
    """V2VNet's GNN (:mod:`bm2cp.models.fusion.v2vnet`): ``rounds`` K of message passing (OpenCOOD
    ``num_iteration``: 2), ``kernel`` of the message conv and of the ConvGRU convs (OpenCOOD: 3).

    lite: ``rounds`` 1 (pointpillars_lite.yaml), the CPU cost: a lite train step (batch 2 x 3 agents, 1 thread,
    benchmarks/bench_detector.py, 2 runs each): 7.8 - 12.0 s at K = 2, 3.6 - 3.7 s at K = 1 (1.6 - 1.8 x attention's
    step of the same run); one round still carries every agent's message to the ego (the graph is complete), through the ConvGRU."""

    rounds: int = ranged(2, ge=1, le=16)
    kernel: int = ranged(3, ge=1, le=15)

    def __post_init__(self) -> None:
        if self.kernel % 2 == 0:
            raise ConfigError(f"fusion.v2vnet.kernel: {self.kernel} must be odd")


@dataclass(kw_only=True)
class CoBEVTConfig:
    """CoBEVT's fused axial attention (:mod:`bm2cp.models.fusion.cobevt`; OpenCOOD ``point_pillar_cobevt.yaml``):
    ``depth`` blocks, ``window`` P, ``dim_head`` channels per head (heads = channels / dim_head), ``ffn_ratio``
    FFN width / channels (the field: 256 / 256), ``dropout``, ``max_agents`` L of the relative position table.

    lite: ``depth`` 1 (pointpillars_lite.yaml), the CPU cost: a lite train step (batch 2 x 3 agents, 1 thread,
    benchmarks/bench_detector.py, 2 runs each): 9.7 - 10.0 s at depth 3, 3.8 - 4.0 s at depth 1 (1.7 - 2.0 x
    attention's step of the same run); the one block keeps local window and global grid attention, so the whole map is still mixed."""

    depth: int = ranged(3, ge=1, le=32)
    window: int = ranged(4, ge=1, le=64)
    dim_head: int = ranged(32, ge=1, le=MAX_WIDTH)
    ffn_ratio: float = ranged(1.0, gt=0.0, le=16.0)
    dropout: float = ranged(0.1, ge=0.0, lt=1.0)
    max_agents: int = ranged(5, ge=1, le=64)


@dataclass(kw_only=True)
class DiscoNetConfig:
    """DiscoNet's edge network (:mod:`bm2cp.models.fusion.disconet`): the widths of the 1x1 conv + BN + ReLU
    layers between the ``2C`` input and the one-channel edge weight (the field: 128, 32, 8)."""

    hidden: list[int] = ranged(default_factory=lambda: [128, 32, 8], ge=1, le=MAX_WIDTH)

    def __post_init__(self) -> None:
        if not self.hidden:
            raise ConfigError(f"fusion.disconet.hidden: {self.hidden} must be a non-empty list of positive widths")


@dataclass(kw_only=True)
class DistillConfig:
    """DiscoNet's knowledge distillation (:mod:`bm2cp.models.distill`; read by ``disconet`` only).

    ``teacher``: the early-fusion teacher's run folder, checkpoint folder or ``model.safetensors`` (relative to
    the working directory), or packaged weights ``pretrained:<name>`` (:mod:`bm2cp.pretrained`; the lite
    experiments' default is ``pretrained:lite-early``); needed for training only. ``weight``: lambda on the per-cell KL divergence
    ``sum_c p_T log(p_T / p_S)``, averaged over cells; 0 trains the student without a teacher.

    The default is the field's lambda = 1e4 (the BM2CP release, github.com/byzhaoAI/BM2CP,
    ``dair_disconet.yaml``; HEAL, github.com/yifanlu0227/HEAL, ``lidar_disco.yaml``), which multiplies
    ``nn.KLDivLoss``'s mean over *elements*, i.e. the per-cell KL divided by C = 256 (HEAL's fused channels,
    ours at full scale): 1e4 / 256 per cell. Stated per cell, the weight against the detection loss does not
    change with the channel count (the lite scale's 96 channels would otherwise get 2.7x more).
    """

    teacher: str = ""
    weight: float = ranged(1e4 / 256, ge=0.0, le=1e6)


@dataclass(kw_only=True)
class When2comConfig:
    """When2com's handshake (:mod:`bm2cp.models.comm.when2com`; OpenCOOD ``dair_when2com.yaml``, original
    ``mrms_when2com.yml``): conv3x3-BN-ReLU ``encoder_channels`` / ``encoder_strides`` on each agent's own map,
    key / query MLPs of ``mlp_hidden`` widths to ``key_size`` / ``query_size``, test-time link pruning of
    weights <= ``prune_threshold`` (the original's 0.2)."""

    query_size: int = ranged(32, ge=1, le=MAX_WIDTH)
    key_size: int = ranged(256, ge=1, le=MAX_WIDTH)
    mlp_hidden: list[int] = ranged(default_factory=lambda: [256, 128], ge=1, le=MAX_WIDTH)
    encoder_channels: list[int] = ranged(default_factory=lambda: [512, 256, 256, 256, 256], ge=1, le=MAX_WIDTH)
    encoder_strides: list[int] = ranged(default_factory=lambda: [1, 1, 2, 1, 2], ge=1, le=8)
    prune_threshold: float = ranged(0.2, ge=0.0, lt=1.0)

    def __post_init__(self) -> None:
        if len(self.encoder_channels) != len(self.encoder_strides):
            raise ConfigError(f"fusion.when2com: encoder_channels {self.encoder_channels} and encoder_strides "
                              f"{self.encoder_strides} need equal lengths")


@dataclass(kw_only=True)
class V2XViTConfig:
    """V2X-ViT (:mod:`bm2cp.models.fusion.v2xvit`; OpenCOOD ``point_pillar_v2xvit.yaml``): ``depth`` layers;
    HMSA ``heads`` x ``dim_head``; MSwin branches ``windows`` with ``window_heads`` x ``window_dim_heads``;
    ``ffn_ratio`` FFN width / channels (256 / 256); ``dropout``; ``dpe_ratio`` sinusoid steps per frame of
    delay (OpenCOOD ``RTE_ratio``).

    lite (pointpillars_lite.yaml), the CPU cost: ``depth`` 1, ``windows`` [4, 16] (the field's smallest and
    largest), ``window_heads`` [3, 1] x ``window_dim_heads`` [16, 48] (48-channel branches); HMSA, multi-scale
    windows with split attention and the DPE all kept. A lite train step (batch 2 x 3 agents, 1 thread,
    benchmarks/bench_detector.py, 2 runs each): 14.9 - 22.9 s at the field's 3 layers x [4, 8, 16] x 96 channels,
    4.7 - 4.8 s here (2.1 - 2.5 x attention's step of the same run)."""

    depth: int = ranged(3, ge=1, le=32)
    heads: int = ranged(8, ge=1, le=64)
    dim_head: int = ranged(32, ge=1, le=MAX_WIDTH)
    windows: list[int] = ranged(default_factory=lambda: [4, 8, 16], ge=1, le=256)
    window_heads: list[int] = ranged(default_factory=lambda: [16, 8, 4], ge=1, le=64)
    window_dim_heads: list[int] = ranged(default_factory=lambda: [16, 32, 64], ge=1, le=MAX_WIDTH)
    ffn_ratio: float = ranged(1.0, gt=0.0, le=16.0)
    dropout: float = ranged(0.3, ge=0.0, lt=1.0)
    dpe_ratio: float = ranged(2.0, ge=0.0, le=1000.0)

    def __post_init__(self) -> None:
        if not len(self.windows) == len(self.window_heads) == len(self.window_dim_heads) >= 1:
            raise ConfigError(f"fusion.v2xvit: windows, window_heads and window_dim_heads need equal, non-zero "
                              f"lengths: {self.windows}, {self.window_heads}, {self.window_dim_heads}")


FCooperStage = Literal["pillars", "backbone"]


@dataclass(kw_only=True)
class FusionConfig:
    """``fcooper_stage``: where ``fcooper`` / ``max`` takes its max. ``pillars`` (default): over the warped
    pillar BEV features before the backbone, collaborators sending their non-empty pillars, then backbone and
    head on the fused ego map, as the original's voxel feature fusion (Chen et al. 2019, VFF: maxout over
    voxel features before the detection network). ``backbone``: over the post-ReLU backbone outputs, dense,
    as OpenCOOD's re-implementation.

    ``attention_temperature``: the softmax temperature of the per-cell attention (attention, Where2comm,
    BM2CP; 1 in training, as the field's). Below 1 at evaluation it sharpens the trained weights toward the
    agent they prefer (``experiments/fusion_probe.py`` measures how much weight the ego keeps).

    ``multiscale``: fuse at every backbone stage, as the BM2CP / Where2comm releases and OpenCOOD's AttFuse do
    (:mod:`bm2cp.models.multiscale`): collaborators send their selected level-0 cells, the ego computes levels
    1 .. L-1 from what it received (in the sender's frame), warps and fuses each level with a fusion of its own,
    then the deblocks, concat, shrink header (``backbone.shrink_channels``) and head. False (default): one
    fusion after the whole backbone. For the per-cell fusions: attention, where2comm, concat, fcooper / max at
    ``fcooper_stage: backbone``, and bm2cp (every ``collab.strategy``). Needs ``backbone.upsample_strides[0]``
    1 (level 0 on the head's grid, where the confidence is scored) and a grid divisible by every stage stride.
    ``multiscale_shortcut``: the releases' variant: each collaborator also sends its dense levels 1 .. L-1,
    computed from its *unmasked* map, and the ego fuses those; they are messages and counted as such (the
    releases count none of it). Needs ``multiscale``."""

    attention_heads: int = ranged(4, ge=1, le=64)
    attention_temperature: float = ranged(1.0, gt=0.0, le=100.0)
    fcooper_stage: FCooperStage = "pillars"
    multiscale: bool = False
    multiscale_shortcut: bool = False
    v2vnet: V2VNetConfig = field(default_factory=V2VNetConfig)
    cobevt: CoBEVTConfig = field(default_factory=CoBEVTConfig)
    when2com: When2comConfig = field(default_factory=When2comConfig)
    v2xvit: V2XViTConfig = field(default_factory=V2XViTConfig)
    disconet: DiscoNetConfig = field(default_factory=DiscoNetConfig)

    def __post_init__(self) -> None:
        if self.multiscale_shortcut and not self.multiscale:
            raise ConfigError("fusion.multiscale_shortcut: the shortcut is a variant of fusion.multiscale, "
                              "which is false")


@dataclass(kw_only=True)
class DetectorConfig:
    """``bn_momentum``: BatchNorm momentum of every part (0.01 full, 0.1 lite: see ResNetBEVBackbone)."""

    scale: Literal["lite", "full"] = "lite"
    bn_momentum: float = ranged(0.01, ge=0.0, le=1.0)
    grid: GridConfig = field(default_factory=GridConfig)
    pillars: PillarConfig = field(default_factory=PillarConfig)
    backbone: BackboneConfig = field(default_factory=BackboneConfig)
    head: HeadConfig = field(default_factory=HeadConfig)
    comm: CommConfig = field(default_factory=CommConfig)
    fusion: FusionConfig = field(default_factory=FusionConfig)
    distill: DistillConfig = field(default_factory=DistillConfig)


merge_params = merge_mappings  # model params merge over their preset like config files over their base


def detector_config(params: dict[str, Any] | None = None) -> DetectorConfig:
    """The scale's YAML preset (``params["scale"]``, default ``lite``) with ``params`` merged over it."""
    params = dict(params or {})
    scale = params.get("scale", "lite")
    if scale not in SCALES:
        raise ConfigError(f"model.params.scale: {scale!r} is not one of {list(SCALES)}")
    path = CONFIG_DIR / f"pointpillars_{scale}.yaml"
    base = read_yaml_mapping(path)
    return config_from_dict(DetectorConfig, merge_params(base, params), source=str(path))
