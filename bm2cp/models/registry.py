"""Named parts of the composed methods: collaborative fusions, communications and modal fusions.

Every method of the zoo is a composition of shared parts (:mod:`bm2cp.models.zoo`,
:mod:`bm2cp.models.bm2cp_model`). The parts a config or a builder may choose by name are registered here, one
registry per kind, each a mapping from a name to a factory:

- :data:`COLLAB_FUSIONS`: ``factory(cfg: DetectorConfig, *, channels: int) -> CollabFusion``, the ego's fusion
  of its map and the received, warped maps (:class:`~bm2cp.models.parts.CollabFusion`; ``channels``: of the
  maps it fuses). BM2CP's ``collab.strategy`` names one; the zoo's intermediate-fusion baselines are built
  from them (:func:`bm2cp.models.zoo.feature_fusion`).
- :data:`COMMUNICATIONS`: ``factory(cfg: DetectorConfig, *, channels: int) -> Communication``, what each
  collaborator sends (:class:`~bm2cp.models.parts.Communication`; ``channels``: of its maps). The zoo's
  baselines are built from them; BM2CP sends its own preference-selected cells.
- :data:`MODAL_FUSIONS`: ``factory(cfg: BM2CPConfig, *, channels: int) -> CategorisedModalFusion``, BM2CP's
  per-agent fusion of its camera and LiDAR BEV maps; BM2CP's ``modal.strategy`` names one.

A part of another package registers itself the same way, in a module that an experiment's ``imports:`` or a
``bm2cp.methods`` entry point names (:mod:`bm2cp.plugins`)::

    from bm2cp.models.registry import COLLAB_FUSIONS

    @COLLAB_FUSIONS.register("gated_mean", multiscale=True)
    def gated_mean(cfg, *, channels):
        return GatedMeanFusion(channels=channels)

after which ``model: {name: bm2cp, params: {collab: {strategy: gated_mean}}}`` runs BM2CP with it. A name not
registered is looked up once more after the entry points are loaded, then refused with a ConfigError naming
the config key and the registered names.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Callable, Generic, Protocol, TypeVar

from bm2cp.errors import ConfigError
from bm2cp.models.comm.dense import DenseCommunication
from bm2cp.models.comm.occupied import OccupiedCommunication
from bm2cp.models.comm.where2comm import Where2commCommunication
from bm2cp.models.fusion.attention import AttentionFusion
from bm2cp.models.fusion.cobevt import CoBEVTFusion
from bm2cp.models.fusion.collab import ConcatFusion, MaxFusion
from bm2cp.models.fusion.disconet import DiscoFusion
from bm2cp.models.fusion.modal_fusion import (
    BiasedModalFusion, CategorisedModalFusion, EqualModalFusion, SumModalFusion,
)
from bm2cp.models.fusion.v2vnet import V2VNetFusion
from bm2cp.models.fusion.v2xvit import V2XViTFusion
from bm2cp.models.fusion.when2com import When2comFusion
from bm2cp.models.parts import CollabFusion, Communication

if TYPE_CHECKING:
    from bm2cp.models.bm2cp_config import BM2CPConfig
    from bm2cp.models.comm.when2com import When2comCommunication
    from bm2cp.models.config import DetectorConfig


class CollabFusionFactory(Protocol):
    def __call__(self, cfg: DetectorConfig, *, channels: int) -> CollabFusion: ...


class CommunicationFactory(Protocol):
    def __call__(self, cfg: DetectorConfig, *, channels: int) -> Communication: ...


class ModalFusionFactory(Protocol):
    def __call__(self, cfg: BM2CPConfig, *, channels: int) -> CategorisedModalFusion: ...


F = TypeVar("F")


@dataclass(frozen=True, kw_only=True)
class Part(Generic[F]):
    """One registered part.

    Attributes:
        name: its registered name. build: its factory. module: the module that registered it.
        multiscale: (collaborative fusions) it fuses cell by cell, so a model with ``fusion.multiscale`` may
            build one per backbone level (:mod:`bm2cp.models.multiscale`).
        communication: (collaborative fusions) the communication it needs, whose per-agent outputs it reads
            (When2com's weights); None for a fusion of any received maps.
    """

    name: str
    build: F
    module: str
    multiscale: bool = False
    communication: str | None = None


class Registry(Generic[F]):
    """Parts of one kind by name (``kind`` names them in messages)."""

    def __init__(self, *, kind: str) -> None:
        self.kind = kind
        self._parts: dict[str, Part[F]] = {}

    def register(self, name: str, *, multiscale: bool = False,
                 communication: str | None = None) -> Callable[[F], F]:
        """Decorator adding the factory under ``name``. Another factory under a registered name is an error;
        the same one again is not, nor the same function of a module imported anew (a reload)."""
        if not name or not isinstance(name, str):
            raise ValueError(f"{self.kind}: a part's name must be a non-empty string, got {name!r}")

        def deco(build: F) -> F:
            old = self._parts.get(name)
            if old is not None and old.build is not build and _origin(old.build) != _origin(build):
                raise ValueError(f"{self.kind} {name!r} is registered twice ({old.module} and "
                                 f"{getattr(build, '__module__', '?')})")
            self._parts[name] = Part(name=name, build=build, module=str(getattr(build, "__module__", "?")),
                                     multiscale=multiscale, communication=communication)
            return build

        return deco

    def __contains__(self, name: object) -> bool:
        """Registered now (no entry point is loaded)."""
        return name in self._parts

    def names(self) -> list[str]:
        """Every registered name, the entry points' included."""
        from bm2cp.plugins import load_entry_points

        load_entry_points()
        return sorted(self._parts)

    def get(self, name: str, *, key: str) -> Part[F]:
        """The part ``name``; a ConfigError naming the config ``key`` when nothing, not even an entry point,
        registers it."""
        if name not in self._parts:
            from bm2cp.plugins import load_entry_points

            load_entry_points()
        if name not in self._parts:
            raise ConfigError(f"{key}: unknown {self.kind} {name!r}; registered: {sorted(self._parts)} (a part of "
                              "another package is registered by importing its module: imports: in the experiment, "
                              "--import, or a bm2cp.methods entry point)")
        return self._parts[name]

    def parts(self) -> list[Part[F]]:
        """The parts registered now, by name (no entry point is loaded)."""
        return [self._parts[n] for n in sorted(self._parts)]

    def provider(self, name: str) -> str | None:
        """The module that registered ``name`` (None when none did; no entry point is loaded)."""
        part = self._parts.get(name)
        return None if part is None else part.module


def _origin(fn: object) -> tuple[str, str]:
    """Where a function was defined: (module, qualified name)."""
    return str(getattr(fn, "__module__", "?")), str(getattr(fn, "__qualname__", "?"))


COLLAB_FUSIONS: Registry[CollabFusionFactory] = Registry(kind="collaborative fusion")
COMMUNICATIONS: Registry[CommunicationFactory] = Registry(kind="communication")
MODAL_FUSIONS: Registry[ModalFusionFactory] = Registry(kind="modal fusion")
#: Every registry of this module (:func:`bm2cp.plugins.providers` reads them).
REGISTRIES: tuple[Registry, ...] = (COLLAB_FUSIONS, COMMUNICATIONS, MODAL_FUSIONS)


# ---------------------------------------------------------------------------------- collaborative fusions
@COLLAB_FUSIONS.register("attention", multiscale=True)
def attention_fusion(cfg: DetectorConfig, *, channels: int) -> AttentionFusion:
    """Per-cell multi-head attention across agents (``fusion.attention_heads``, ``fusion.attention_temperature``)."""
    return AttentionFusion(channels=channels, heads=cfg.fusion.attention_heads,
                           temperature=cfg.fusion.attention_temperature)


@COLLAB_FUSIONS.register("max", multiscale=True)
def max_fusion(cfg: DetectorConfig, *, channels: int) -> MaxFusion:
    """F-Cooper's element-wise max over the agents holding data at a cell."""
    return MaxFusion(channels=channels)


@COLLAB_FUSIONS.register("concat", multiscale=True)
def concat_fusion(cfg: DetectorConfig, *, channels: int) -> ConcatFusion:
    """[ego, max of collaborators] concatenated and mixed by a 1x1 conv."""
    return ConcatFusion(channels=channels, bn_momentum=cfg.bn_momentum)


@COLLAB_FUSIONS.register("v2vnet")
def v2vnet_fusion(cfg: DetectorConfig, *, channels: int) -> V2VNetFusion:
    """V2VNet's rounds of masked mean messages and ConvGRU updates (``fusion.v2vnet``)."""
    return V2VNetFusion(channels=channels, rounds=cfg.fusion.v2vnet.rounds, kernel=cfg.fusion.v2vnet.kernel)


@COLLAB_FUSIONS.register("cobevt")
def cobevt_fusion(cfg: DetectorConfig, *, channels: int) -> CoBEVTFusion:
    """CoBEVT's fused axial attention over agents x cells (``fusion.cobevt``)."""
    f = cfg.fusion.cobevt
    return CoBEVTFusion(channels=channels, depth=f.depth, window=f.window, dim_head=f.dim_head,
                        ffn_ratio=f.ffn_ratio, dropout=f.dropout, max_agents=f.max_agents)


@COLLAB_FUSIONS.register("v2xvit")
def v2xvit_fusion(cfg: DetectorConfig, *, channels: int) -> V2XViTFusion:
    """V2X-ViT's delay-aware heterogeneous agent attention and multi-scale window attention (``fusion.v2xvit``)."""
    f = cfg.fusion.v2xvit
    return V2XViTFusion(channels=channels, depth=f.depth, heads=f.heads, dim_head=f.dim_head, windows=f.windows,
                        window_heads=f.window_heads, window_dim_heads=f.window_dim_heads,
                        ffn_ratio=f.ffn_ratio, dropout=f.dropout, dpe_ratio=f.dpe_ratio)


@COLLAB_FUSIONS.register("disconet")
def disconet_fusion(cfg: DetectorConfig, *, channels: int) -> DiscoFusion:
    """DiscoNet's per-cell edge weights softmaxed over agents (``fusion.disconet``)."""
    return DiscoFusion(channels=channels, hidden=cfg.fusion.disconet.hidden, bn_momentum=cfg.bn_momentum)


@COLLAB_FUSIONS.register("when2com", communication="when2com")
def when2com_fusion(cfg: DetectorConfig, *, channels: int) -> When2comFusion:
    """When2com's sum of the agents' maps weighted by the handshake's attention (its communication's output)."""
    return When2comFusion(channels=channels)


# ------------------------------------------------------------------------------------------ communications
@COMMUNICATIONS.register("dense")
def dense_communication(cfg: DetectorConfig, *, channels: int) -> DenseCommunication:
    """Every cell of every collaborator's map."""
    return DenseCommunication()


@COMMUNICATIONS.register("occupied")
def occupied_communication(cfg: DetectorConfig, *, channels: int) -> OccupiedCommunication:
    """The non-empty cells (F-Cooper's pillars)."""
    return OccupiedCommunication()


@COMMUNICATIONS.register("where2comm")
def where2comm_communication(cfg: DetectorConfig, *, channels: int) -> Where2commCommunication:
    """Where2comm's confidence-selected sparse cells (``comm``)."""
    c = cfg.comm
    return Where2commCommunication(threshold=c.threshold, smooth_kernel=c.smooth_kernel, smooth_sigma=c.smooth_sigma,
                                   random_topk_train=c.random_topk_train)


@COMMUNICATIONS.register("when2com")
def when2com_communication(cfg: DetectorConfig, *, channels: int) -> When2comCommunication:
    """When2com's request / match / select handshake (``fusion.when2com``). Its key / query MLPs flatten the
    backbone's output map, so the backbone's channels and grid fix their sizes."""
    from bm2cp.models.comm.when2com import When2comCommunication
    from bm2cp.models.zoo import bev_backbone  # the zoo imports this module: imported here, not at the top

    network = bev_backbone(cfg, in_channels=cfg.pillars.channels)
    w = cfg.fusion.when2com
    return When2comCommunication(
        channels=network.out_channels, map_shape=cfg.grid.spec().downsample(network.stride).shape,
        query_size=w.query_size, key_size=w.key_size, mlp_hidden=w.mlp_hidden, encoder_channels=w.encoder_channels,
        encoder_strides=w.encoder_strides, prune_threshold=w.prune_threshold, bn_momentum=cfg.bn_momentum,
    )


# ------------------------------------------------------------------------------------------- modal fusions
@MODAL_FUSIONS.register("biased")
def biased_modal_fusion(cfg: BM2CPConfig, *, channels: int) -> BiasedModalFusion:
    """BM2CP's LiDAR-guided modal fusion with the camera-voxel filter (``modal``)."""
    m = cfg.bm2cp.modal
    return BiasedModalFusion(channels=channels, num_heads=m.num_heads, token_grid=tuple(m.token_grid),
                             filter_threshold=m.filter_threshold)


@MODAL_FUSIONS.register("equal")
def equal_modal_fusion(cfg: BM2CPConfig, *, channels: int) -> EqualModalFusion:
    """Table 3a: equal (unguided) modal fusion."""
    return EqualModalFusion(channels=channels)


@MODAL_FUSIONS.register("none")
def sum_modal_fusion(cfg: BM2CPConfig, *, channels: int) -> SumModalFusion:
    """Table 3a: camera and LiDAR cells simply added."""
    return SumModalFusion(channels=channels)


def collab_fusion_part(name: str, cfg: DetectorConfig, *, key: str, communication: str) -> Part[CollabFusionFactory]:
    """The collaborative fusion ``name`` checked to fit a model with ``cfg`` whose collaborators send with
    ``communication``: a ConfigError naming ``key`` when it needs another communication, or when
    ``fusion.multiscale`` is set and it has no multi-scale form."""
    part = COLLAB_FUSIONS.get(name, key=key)
    if part.communication is not None and part.communication != communication:
        raise ConfigError(f"{key}: the {name!r} fusion reads the outputs of the {part.communication!r} "
                          f"communication; this model sends with {communication!r}")
    if cfg.fusion.multiscale and not part.multiscale:
        multi = [p.name for p in COLLAB_FUSIONS.parts() if p.multiscale]
        raise ConfigError(f"fusion.multiscale: the {name!r} fusion has no multi-scale form (multi-scale fusion "
                          f"is for the per-cell fusions: {', '.join(multi)})")
    return part


__all__ = ["COLLAB_FUSIONS", "COMMUNICATIONS", "CollabFusionFactory", "CommunicationFactory", "MODAL_FUSIONS",
           "ModalFusionFactory", "Part", "REGISTRIES", "Registry", "collab_fusion_part"]
