"""Multi-scale intermediate fusion: the BM2CP / Where2comm releases' detector (``fusion.multiscale: true``).

The single-scale :class:`~bm2cp.models.collaboration.FeatureFusion` fuses once, after the whole backbone.
The releases fuse at each of the backbone's stages (REFERENCES.md section 11: BM2CP's
``point_pillar_bm2cp.py`` / ``attentioncomm.py``, Where2comm's ``point_pillar_where2comm.py``, OpenCOOD's
AttFuse ``att_bev_backbone.py``). :class:`MultiScaleFeatureFusion` does, split at the link like every
strategy::

    sender (every agent, own frame)
      encoders + modal fusion --stage 0--> level 0 (A_tot, C_0, ny, nx) on the head grid
      [confidence / importance: the agent's own full map, stages 1..L-1 + deblocks + concat + shrink (+ head)]
      --communication (the same selection as single scale)--> level-0 cells, sparse bev messages
    receiver (each sample's ego)
      each received level 0 densified in the sender's frame (zeros on unsent cells); the ego's own level 0
      --stages 1..L-1, in the sender's frame--> levels 1..L-1 of every row it holds    (LevelMaps, "sender")
      --warp each level into the ego frame, at its own resolution--> LevelMaps ("ego"), per-level masks
      --one fusion per level (LevelFusions)--> L fused maps (B, C_l, ny_l, nx_l)
      --deblocks, concat, shrink header (``backbone.decode_levels``)--> (B, C_out, ny, nx) --> head

Everything the receiver fuses is computed from what it received, so the counted message volume (level-0
values and indices, :mod:`bm2cp.models.comm.levels`) is all the fusion saw. The variant
``fusion.multiscale_shortcut`` reproduces the releases: each collaborator also sends its dense levels
1..L-1 computed from its *unmasked* map (``Message.level``), which the ego fuses as received; those messages are
counted (the releases count none of it, and their comm figure is agent 0's mask mean only).

Built by :func:`collab_fusion` / :func:`feature_collaboration` from ``fusion.multiscale`` (the zoo's
attention, where2comm, concat, max and bm2cp); with the setting off they build exactly the single-scale
:class:`FeatureFusion` of before (same parts, same construction order, same state-dict keys). ``bm2cp eval
--fusion no_fusion / late`` on a multi-scale model runs :class:`MultiScaleNoFusion` / :class:`MultiScaleLateFusion`
(each agent's levels through their fusions alone, :meth:`MultiScaleFeatureFusion.alone_maps`).

Choices (where the releases and the paper say nothing, or differ from this package):

- Level 0 must lie on the head's grid (``backbone.upsample_strides[0] == 1``, true of the lite and full
  presets): the communication selects on the confidence map of that grid and the same cells are sent. The
  releases resize their mask bilinearly to level 0; with equal grids there is nothing to resize.
- Masks of the coarser levels: a collaborator's level-``l`` cell holds data where it lies over at least one
  received level-0 cell (the sent mask max-pooled by the stage's stride, in the sender's frame, then warped
  with nearest sampling); elsewhere its features are the stages' response to zeros and carry nothing about
  the scene, so the fusion does not attend to them. A level received dense (the shortcut) holds data on every
  cell. The releases pass no masks (their fusion attends to every warped cell, zeros outside a view).
- The confidence (Where2comm; BM2CP with ``preference.importance: detection_head``) is the head's score on
  each agent's own full map, as in the releases. ``confidence_input: fused_alone`` (this package's default)
  passes each level through its fusion with the agent alone first (what the head reads wherever the ego fuses
  nothing: this package's attention has learned projections, so unlike the releases' parameter-free
  attention it is not the identity on one agent); ``features`` reads the raw levels (the releases' maps).
  BM2CP's learned importance head reads the agent's own full map (deblocks, concat, shrink), the map the
  single-scale model gives it.
- The sender's scoring is a side pass (:func:`~bm2cp.models.norm_stats.evaluation_statistics`): its levels
  1..L-1 (unless the shortcut sends them), its decode and its fused-alone maps are normalised by the BatchNorm
  running statistics of the receiver's detection path, without updating them, in training as at evaluation.
  Tracked on both passes, the deblocks' statistics averaged BM2CP's raw unfused maps with the fused ones, and
  evaluation normalised the head's input with that mix; normalised by the batch in training but by the running
  statistics at evaluation, the importance head read at evaluation maps it was not trained on and lost its
  calibration. The releases track both passes.
- The ego's levels are recomputed on the ego side from its own level 0 (it needs no link to itself): the same
  values as its full map's levels. BatchNorm of stages 1..L-1 then sees, in training, the egos' maps and the
  received (masked) maps: what the receiver computes on.
- A level above 0 whose level-0 message did not arrive is ignored (the shortcut's upper levels complete a
  level-0 message, they do not replace it).
- Per-level attention is this package's :class:`~bm2cp.models.fusion.attention.AttentionFusion` at each
  level's width (``fusion.attention_heads`` heads each); the releases use a parameter-free scaled dot-product
  attention per level.
"""

from __future__ import annotations

import math
from contextlib import nullcontext
from dataclasses import replace
from typing import TYPE_CHECKING, Callable, Sequence

import torch
import torch.nn.functional as F
from torch import nn

from bm2cp.errors import ConfigError
from bm2cp.models.collaboration import (
    CONFIDENCE_INPUTS, Collaboration, ConfidenceInput, FeatureFusion, LateFusion, NoCollaboration, Transmission,
    fuse_alone,
)
from bm2cp.models.comm.levels import carry_level0, upper_level_messages
from bm2cp.models.comm.message import Message
from bm2cp.models.fusion.collab import fused_features
from bm2cp.models.fusion.warp import warp_bev, warp_cells
from bm2cp.models.norm_stats import evaluation_statistics
from bm2cp.models.parts import (
    AgentContext, AgentFeatures, BEVGridSpec, CollabFusion, Communication, LevelMaps, ModelOutput, sample_offsets,
)
from bm2cp.models.select import select_agents

if TYPE_CHECKING:
    from bm2cp.models.config import DetectorConfig


class LevelFusions(nn.Module):
    """One collaborative fusion per backbone level; level ``l`` fuses ``C_l``-channel maps.

    ``forward(levels, record_len, context=None)``: ``levels`` a :class:`LevelMaps` in the ego frames (A_tot rows,
    ego first per sample, with masks) -> :class:`LevelMaps` of B fused maps (ego frames, no masks).
    ``alone(maps, is_infrastructure)``: each row's levels fused with itself alone
    (:func:`~bm2cp.models.collaboration.fuse_alone` at every level).
    """

    def __init__(self, fusions: Sequence[CollabFusion]) -> None:
        super().__init__()
        if not fusions:
            raise ValueError("multi-scale fusion needs one fusion per level, got none")
        self.levels = nn.ModuleList(fusions)
        self.level_channels = tuple(int(f.out_channels) for f in fusions)
        self.needs_context = any(f.needs_context for f in fusions)

    def forward(self, levels: LevelMaps, record_len: torch.Tensor, context: AgentContext | None = None) -> LevelMaps:
        if levels.frame != "ego" or levels.masks is None:
            raise ValueError("the per-level fusion reads maps warped into the ego frames, with their masks")
        fused = []
        for fusion, x, m in zip(self.levels, levels.maps, levels.masks):
            kwargs = {"context": context} if fusion.needs_context else {}
            fused.append(fusion(x, m, record_len, **kwargs))
        return LevelMaps(maps=fused, grids=list(levels.grids), masks=None, frame="ego")

    def alone(self, maps: Sequence[torch.Tensor], *, is_infrastructure: torch.Tensor) -> list[torch.Tensor]:
        return [fuse_alone(f, x, is_infrastructure=is_infrastructure) for f, x in zip(self.levels, maps)]


def level_grids(backbone, grid0: BEVGridSpec) -> list[BEVGridSpec]:
    """The grids of the backbone's levels, from level 0's (``grid0``)."""
    s0 = backbone.level_strides[0]
    return [grid0.downsample(s // s0) for s in backbone.level_strides]


def _pool(mask: torch.Tensor, stride: int) -> torch.Tensor:
    """(N, 1, h, w) {0, 1} mask -> (N, 1, ceil(h / s), ceil(w / s)): 1 over any 1 (the stride-s stage's grid)."""
    return mask if stride == 1 else F.max_pool2d(mask, stride, ceil_mode=True)


def received_levels(
    backbone, own: AgentFeatures, messages: list[list[Message]], record_len: torch.Tensor
) -> LevelMaps:
    """Every level of what each ego holds, computed in the senders' frames.

    Args:
        backbone: the detector's backbone (``stage_maps``, ``level_strides``).
        own: every agent's level 0 (own frames); only the ego rows are read (each ego's own map).
        messages: per sample, the bev messages that arrived (level 0, and the shortcut's upper levels).
        record_len: (B,) agents per sample.

    Returns:
        :class:`LevelMaps` (``frame="sender"``, A_tot rows): each ego's levels from its own level 0 (mask 1); each
        collaborator whose level 0 arrived, its levels from that map densified (zeros on unsent cells; a level
        that arrived dense is used as received) with their masks; zeros and mask 0 for the other rows.
        ``to_ego``: the transforms that came with the messages (the identity for the egos).
    """
    bev = own.bev
    a, _, ny, nx = bev.shape
    offsets = sample_offsets(record_len)
    strides = backbone.level_strides
    # The rows the receiver holds: the egos' own maps, then every received level 0.
    rows = list(offsets)
    level0 = [bev[e] for e in offsets]
    sent = [bev.new_ones((1, ny, nx)) for _ in offsets]
    to_ego = torch.eye(4, dtype=torch.float32, device=bev.device).repeat(a, 1, 1)
    for start, msgs in zip(offsets, messages):
        for m in msgs:
            if m.kind == "bev" and m.level == 0:
                rows.append(start + m.sender)
                level0.append(m.to_dense())
                sent.append(m.sent_mask())
                to_ego[start + m.sender] = m.transform
    slot = {row: k for k, row in enumerate(rows)}
    upper: dict[tuple[int, int], torch.Tensor] = {}
    for start, msgs in zip(offsets, messages):
        for m in msgs:
            if m.kind == "bev" and m.level > 0 and start + m.sender in slot:
                upper[(slot[start + m.sender], m.level)] = m.values
    x, mask = torch.stack(level0), torch.stack(sent)
    maps, masks = [x], [mask]
    for lvl in range(1, len(strides)):
        mask = _pool(mask, strides[lvl] // strides[lvl - 1])
        have = [k for k in range(len(rows)) if (k, lvl) in upper]
        need = [k for k in range(len(rows)) if (k, lvl) not in upper]  # the egos at least
        need_idx = torch.tensor(need, dtype=torch.long, device=bev.device)
        y = backbone.stage_maps(x if not have else x.index_select(0, need_idx), first=lvl, last=lvl + 1)[0]
        if have:
            have_idx = torch.tensor(have, dtype=torch.long, device=bev.device)
            got = torch.stack([upper[(k, lvl)] for k in have])
            if tuple(got.shape[1:]) != tuple(y.shape[1:]):
                raise ValueError(f"level-{lvl} message {tuple(got.shape[1:])} does not match the level "
                                 f"{tuple(y.shape[1:])}")
            y = y.new_zeros((len(rows),) + tuple(y.shape[1:])).index_copy(0, need_idx, y).index_copy(0, have_idx, got)
            mask = mask.index_fill(0, have_idx, 1.0)
        x = y
        maps.append(x)
        masks.append(mask)
    row_idx = torch.tensor(rows, dtype=torch.long, device=bev.device)
    scatter = lambda t: t.new_zeros((a,) + tuple(t.shape[1:])).index_copy(0, row_idx, t)  # noqa: E731
    return LevelMaps(maps=[scatter(t) for t in maps], grids=level_grids(backbone, own.grid),
                     masks=[scatter(t) for t in masks], frame="sender", to_ego=to_ego)


def warp_levels(levels: LevelMaps, record_len: torch.Tensor) -> LevelMaps:
    """:class:`LevelMaps` in the senders' frames -> in each sample's ego frame, every level on its own grid
    (bilinear, :func:`~bm2cp.models.fusion.warp.warp_cells`; masks nearest). The ego rows stay as they are;
    a collaborator's row is warped at the levels where it holds some data (elsewhere it stays zero, mask 0)."""
    if levels.frame != "sender" or levels.masks is None or levels.to_ego is None:
        raise ValueError("warp_levels reads levels in the senders' frames, with their masks and transforms")
    ego = torch.zeros(levels.maps[0].shape[0], dtype=torch.bool, device=levels.maps[0].device)
    ego[sample_offsets(record_len)] = True
    maps, masks = [], []
    for x, m, grid in zip(levels.maps, levels.masks, levels.grids):
        idx = torch.nonzero((m.flatten(1) > 0).any(dim=1) & ~ego, as_tuple=False).reshape(-1)
        if idx.numel():
            t = levels.to_ego.index_select(0, idx)
            part = x.index_select(0, idx)
            r, c, h, w = part.shape
            warped = warp_cells(part.permute(0, 2, 3, 1).reshape(r * h * w, c), t, grid).permute(0, 3, 1, 2)
            x = x.index_copy(0, idx, warped)
            m = m.index_copy(0, idx, warp_bev(m.index_select(0, idx), t, grid, mode="nearest"))
        maps.append(x)
        masks.append(m)
    return LevelMaps(maps=maps, grids=list(levels.grids), masks=masks, frame="ego", to_ego=None)


def receive_levels(
    backbone, own: AgentFeatures, messages: list[list[Message]], record_len: torch.Tensor
) -> LevelMaps:
    """What each ego fuses at every level: :func:`received_levels` then :func:`warp_levels` (A_tot rows in
    each sample's ego frame, with masks)."""
    return warp_levels(received_levels(backbone, own, messages, record_len), record_len)


def _of_kind(messages: list[list[Message]], kinds: tuple[str, ...]) -> list[list[Message]]:
    return [[m for m in msgs if m.kind in kinds] for msgs in messages]


class MultiScaleFeatureFusion(Collaboration):
    """Intermediate fusion at every backbone stage (module docstring).

    Args:
        communication: what each collaborator sends (its level-0 cells): dense, Where2comm, BM2CP's preference map.
        fusion: one fusion per level (:class:`LevelFusions`), registered on the detector as ``fusion``.
        confidence_input: the maps the confidence head scores, ``fused_alone`` or ``features`` (module docstring).
        shortcut: also send the dense levels 1..L-1 of each unmasked map (the releases' variant, counted).
    """

    name = "features"

    def __init__(self, *, communication: Communication, fusion: LevelFusions,
                 confidence_input: ConfidenceInput = "features", shortcut: bool = False) -> None:
        if confidence_input not in CONFIDENCE_INPUTS:
            raise ValueError(f"confidence_input must be one of {CONFIDENCE_INPUTS}, got {confidence_input!r}")
        if fusion.needs_context and communication.needs_confidence and confidence_input == "fused_alone":
            raise ValueError("a fusion that needs the agents' context cannot score the fused_alone confidence maps")
        self.communication = communication
        self.fusion = fusion
        self.confidence_input = confidence_input
        self.shortcut = bool(shortcut)

    def parts(self) -> dict[str, nn.Module]:
        return {"communication": self.communication, "fusion": self.fusion}

    def check(self, detector) -> None:
        if detector.has_ego_backbone:
            raise ValueError("multi-scale fusion runs the backbone's stages itself: it cannot fuse before the backbone")
        backbone = detector.backbone
        if not all(hasattr(backbone, k) for k in ("stage_maps", "decode_levels", "level_strides")):
            raise ValueError(f"multi-scale fusion needs a backbone with stages, not {type(backbone).__name__}")
        if tuple(backbone.level_channels) != self.fusion.level_channels:
            raise ValueError(f"level fusions of {self.fusion.level_channels} channels for a backbone whose levels "
                             f"have {tuple(backbone.level_channels)}")
        if backbone.level_strides[0] != backbone.stride:
            raise ValueError(f"level 0 (stride {backbone.level_strides[0]}) must lie on the head's grid (stride "
                             f"{backbone.stride}): backbone.upsample_strides[0] must be 1")
        level_grids(backbone, detector.head.grid)  # raises for a grid the stages do not divide

    # ------------------------------------------------------------------------------------------- sender side
    def transmit(self, detector, batch, *, received_depth=None) -> Transmission:
        feats, cam = detector.encode(batch.points, batch, received_depth=received_depth, backbone=False)
        backbone, comm_part = detector.backbone, self.communication
        x0 = backbone.stage_maps(feats.bev, last=1)[0]
        level0 = backbone.on_grid(feats, x0, backbone.level_strides[0])
        scores_head = comm_part.needs_confidence
        raw_full = comm_part.reads_maps or (scores_head and self.confidence_input == "features")
        levels = [x0]
        if raw_full or scores_head or self.shortcut:
            # levels 1.. of the sender's unmasked map: sent by the shortcut, else only scored (a side pass)
            with nullcontext() if self.shortcut else evaluation_statistics(backbone.stages):
                levels += backbone.stage_maps(x0, first=1)
        with evaluation_statistics(backbone), evaluation_statistics(self.fusion):  # scoring only: a side pass
            full = backbone.decode_levels(levels) if raw_full else None
            agent_head, confidence = None, None
            if scores_head:
                if self.confidence_input == "features":
                    maps = full
                else:  # the constructor refuses a fusion that needs context here, as FeatureFusion does
                    no_rsu = torch.zeros(x0.shape[0], dtype=torch.bool, device=x0.device)
                    maps = backbone.decode_levels(self.fusion.alone(levels, is_infrastructure=no_rsu))
                agent_head = detector.head(maps, level0.grid)
                confidence = agent_head.confidence()
        scored = replace(level0, bev=full) if comm_part.reads_maps else level0
        comm = comm_part(scored, record_len=batch.record_len, to_ego=batch.to_ego, confidence=confidence)
        sent = comm.messages if scored is level0 else carry_level0(comm.messages, x0, batch.record_len)
        if self.shortcut:
            sent = [m + u for m, u in zip(sent, upper_level_messages(sent, levels, batch.record_len))]
        comm = replace(comm, messages=sent)
        depth = cam.messages if cam is not None and cam.messages else [[] for _ in range(batch.batch_size)]
        return Transmission(messages=[d + m for d, m in zip(depth, sent)], features=level0, camera=cam,
                            comm=comm, agent_head=agent_head)

    # ----------------------------------------------------------------------------------------- receiver side
    def receive(self, detector, batch, sent, messages) -> ModelOutput:
        own, comm = sent.features, sent.comm
        levels = receive_levels(detector.backbone, own, _of_kind(messages, ("bev",)), batch.record_len)
        context = None if not self.fusion.needs_context else AgentContext(
            is_infrastructure=batch.is_infrastructure, time_delay=batch.time_delay, agent_weights=comm.agent_weights)
        fused = self.fusion(levels, batch.record_len, context)
        ego = fused_features(detector.backbone.decode_levels(fused.maps), detector.head.grid)
        return ModelOutput(
            head=detector.head(ego.bev, ego.grid), messages=messages, agent_head=sent.agent_head,
            comm_mask=comm.mask, camera=sent.camera, importance=comm.importance, fused=ego.bev,
        )

    # ------------------------------------------------------------------------------------- an agent alone
    def alone_maps(self, detector, feats: AgentFeatures, *, is_infrastructure: torch.Tensor) -> AgentFeatures:
        """Each agent's decoded map as the head reads it where its ego fuses nothing: its own levels, each
        through its fusion with the agent alone, deblocks, concat, shrink (``feats``: before the backbone, own
        frames). The same values as :meth:`receive` on a sample of that agent alone."""
        backbone = detector.backbone
        x0 = backbone.stage_maps(feats.bev, last=1)[0]
        levels = [x0] + backbone.stage_maps(x0, first=1)
        bev = backbone.decode_levels(self.fusion.alone(levels, is_infrastructure=is_infrastructure))
        return replace(backbone.on_grid(feats, x0, backbone.level_strides[0]), bev=bev)


class MultiScaleNoFusion(NoCollaboration):
    """``--fusion no_fusion`` on a multi-scale model: each sample's ego detects on its levels fused alone."""

    def __init__(self, base: MultiScaleFeatureFusion) -> None:
        super().__init__(alone=None)
        self.base = base

    def parts(self) -> dict[str, nn.Module]:
        return {"fusion": self.base.fusion}

    def transmit(self, detector, batch, *, received_depth=None) -> Transmission:
        egos = sample_offsets(batch.record_len)
        feats, cam = detector.encode([batch.points[i] for i in egos], select_agents(batch, egos), backbone=False)
        return Transmission(messages=[[] for _ in range(batch.batch_size)], features=feats, camera=cam)

    def receive(self, detector, batch, sent, messages) -> ModelOutput:
        egos = sample_offsets(batch.record_len)
        feats = self.base.alone_maps(detector, sent.features, is_infrastructure=batch.is_infrastructure[egos])
        return ModelOutput(head=detector.head(feats.bev, feats.grid), messages=messages, camera=sent.camera)


class MultiScaleLateFusion(LateFusion):
    """``--fusion late`` on a multi-scale model: every agent detects on its levels fused alone, collaborators
    send boxes, the ego merges them (:class:`~bm2cp.models.collaboration.LateFusion`)."""

    def __init__(self, base: MultiScaleFeatureFusion) -> None:
        super().__init__(alone=None)
        self.base = base

    def parts(self) -> dict[str, nn.Module]:
        return {"fusion": self.base.fusion}

    def agent_heads(self, detector, batch, *, received_depth=None):
        feats, cam = detector.encode(batch.points, batch, received_depth=received_depth, backbone=False)
        feats = self.base.alone_maps(detector, feats, is_infrastructure=batch.is_infrastructure)
        return feats, cam, detector.head(feats.bev, feats.grid)


# ---------------------------------------------------------------------------------------------- builders
def check_multiscale_config(cfg: DetectorConfig) -> None:
    """Raise :class:`ConfigError` when ``fusion.multiscale`` cannot run on ``cfg``'s backbone and grid."""
    b = cfg.backbone
    if b.upsample_strides[0] != 1:
        raise ConfigError(f"fusion.multiscale: level 0 is sent and must lie on the head's grid: "
                          f"backbone.upsample_strides[0] must be 1, got {b.upsample_strides[0]}")
    grid = cfg.grid.spec()
    cum = math.prod(b.strides)
    if grid.nx % cum or grid.ny % cum:
        raise ConfigError(f"fusion.multiscale: the {grid.nx} x {grid.ny} grid is not divisible by the last "
                          f"stage's stride {cum}")


def collab_fusion(cfg: DetectorConfig, build: Callable[[int], CollabFusion], *, channels: int) -> nn.Module:
    """``build(channels)`` (single scale, exactly as before), or with ``fusion.multiscale`` a
    :class:`LevelFusions` of ``build(filters[l])`` per backbone stage."""
    if not cfg.fusion.multiscale:
        return build(channels)
    check_multiscale_config(cfg)
    return LevelFusions([build(int(c)) for c in cfg.backbone.filters])


def feature_collaboration(cfg: DetectorConfig, *, communication: Communication, fusion: nn.Module,
                          confidence_input: ConfidenceInput) -> Collaboration:
    """:class:`FeatureFusion` of a single fusion, :class:`MultiScaleFeatureFusion` of :class:`LevelFusions`
    (as :func:`collab_fusion` built it)."""
    if isinstance(fusion, LevelFusions):
        return MultiScaleFeatureFusion(communication=communication, fusion=fusion, confidence_input=confidence_input,
                                       shortcut=cfg.fusion.multiscale_shortcut)
    return FeatureFusion(communication=communication, fusion=fusion, confidence_input=confidence_input)


__all__ = [
    "LevelFusions", "MultiScaleFeatureFusion", "MultiScaleLateFusion", "MultiScaleNoFusion", "check_multiscale_config",
    "collab_fusion", "feature_collaboration", "level_grids", "receive_levels", "received_levels", "warp_levels",
]
